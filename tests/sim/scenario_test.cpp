// SPDX-License-Identifier: MIT
// Scenario files: what a user writes is read as documented, and what is wrong in it is named
// with its file and line, and what was expected.
#include "sim/scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "core/units.h"
#include "explore/exploration_summary.h"
#include "sim/simulated_exploration.h"
#include "support/replaced_text.h"
#include "support/temporary_directory.h"

namespace hx::sim {
namespace {

// The shipped circle with one line replaced.
std::string circleWith(const std::string& from, const std::string& to) {
  return hx::testing::replacedText(readFile(modelFile("scenarios/circle.yaml")), from, to);
}

// The shipped sphere with its object replaced.
std::string solidWith(const std::string& object) {
  std::string text = readFile(modelFile("scenarios/sphere.yaml"));
  const std::string from = "  kind: sphere\n  radius_mm: 40\n";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  return text.replace(at, from.size(), object);
}

std::string errorOf(const std::filesystem::path& file) {
  try {
    readScenario(file);
  } catch (const FileError& error) {
    return error.what();
  }
  return "no error";
}

constexpr const char* kPerson =
    "person: {segment_sd_pct: 6, band_offset_sd_mm: 8, band_offset_sd_deg: 6, band_slip_mm_per_min: 1}  # "
    "not "
    "the model: docs/scenarios.md";

// The person: absent, realistic; `ideal`, the model; a map, its keys over the realistic ones.
TEST(Scenario, ThePersonIsRealisticUnlessTheFileSaysOtherwise) {
  const Scenario shipped = readScenario(modelFile("scenarios/circle.yaml"));
  EXPECT_EQ(shipped.person.segment_sd_pct, 6.0);
  EXPECT_EQ(shipped.person.band_offset_sd_mm, 8.0);
  EXPECT_EQ(shipped.person.band_offset_sd_deg, 6.0);
  EXPECT_EQ(shipped.person.band_slip_mm_per_min, 1.0);
  const Scenario absent = parseScenario(circleWith(kPerson, ""), "absent.yaml");
  EXPECT_FALSE(absent.person.isIdeal());
  EXPECT_EQ(absent.person.segment_sd_pct, hand::PersonSpec{}.segment_sd_pct);
  EXPECT_TRUE(parseScenario(circleWith(kPerson, "person: ideal"), "ideal.yaml").person.isIdeal());
  const Scenario some = parseScenario(circleWith(kPerson, "person: {band_offset_sd_deg: 2}"), "some.yaml");
  EXPECT_EQ(some.person.band_offset_sd_deg, 2.0);
  EXPECT_EQ(some.person.band_offset_sd_mm, 8.0);
  // A recording of version 0.1 replays with the only person it had, and its paper noise.
  const Scenario old = parseScenarioOfVersion01(circleWith(kPerson, ""), "old.yaml");
  EXPECT_TRUE(old.person.isIdeal());
  EXPECT_EQ(old.image_noise_sd, 10.0);
  EXPECT_EQ(absent.image_noise_sd, 12.0);
}

TEST(Scenario, AMalformedFileNamesItsLineAndWhatWasExpected) {
  const testing::TemporaryDirectory folder;
  const struct {
    std::string from, to, expected;
  } cases[] = {
      {"shape: circle", "shape: hexagon", "expected circle, triangle, grid or strokes"},
      {"duration_s: 40", "duration_s: forty", "duration_s"},
      {"focal_px: 700", "focal_px: -3", "focal_px"},
      {"noise: {profile: paper}", "noise: {profile: noisy}", "'paper' or 'lab'"},
      {"noise: {profile: paper}", "noise: {profile: paper, light_k: 1500}", "light_k"},
      {"noise: {profile: paper}", "noise: {profile: paper, exposure_stops: 3}", "exposure_stops"},
      {"pace_mm_s: 25", "pace_mm_s: 2", "too slow"},
      {"pace_mm_s: 25", "pace_mm_s: 25\n  fingers: [index, pinky]",
       "expected thumb, index, middle, ring or little"},
      {"pace_mm_s: 25", "pace_mm_s: 25\n  fingers: index", "expected a list of fingers"},
      {"pace_mm_s: 25", "pace_mm_s: 25\n  strategy: zigzag", "expected sweep or guided"},
      {"pace_mm_s: 25", "pace_mm_s: 25\n  strategy: guided", "guided needs a 3D object"},
      {"format: haptic-explorer-scenario 1", "format: something-else 7", "haptic-explorer-scenario 1"},
      {kPerson, "person: average", "expected 'ideal', or a map of segment_sd_pct"},
      {kPerson, "person: {segment_sd_pct: 40}", "segment_sd_pct"},
      {kPerson, "person: {band_offset_sd_mm: -1}", "band_offset_sd_mm"},
      {kPerson, std::string(kPerson) + "\nanalysis: {shape: cone}",
       "expected plane, box, superquadric or superquadrics"},
  };
  for (const auto& c : cases) {
    const std::filesystem::path file = folder / "bad.yaml";
    writeFileAtomically(file, circleWith(c.from, c.to));
    const std::string message = errorOf(file);
    EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.to << " gave: " << message;
  }
  // A misspelt key is named, with the key meant, on its line.
  writeFileAtomically(folder / "typo.yaml", circleWith("pace_mm_s: 25", "pace_mm_sec: 25"));
  const std::string typo = errorOf(folder / "typo.yaml");
  EXPECT_NE(typo.find("typo.yaml:"), std::string::npos) << typo;
  EXPECT_NE(typo.find("unknown key 'pace_mm_sec' (did you mean 'pace_mm_s'?)"), std::string::npos) << typo;
  const std::filesystem::path broken = folder / "broken.yaml";
  writeFileAtomically(broken, "format: haptic-explorer-scenario 1\nname: [unclosed\n");
  EXPECT_NE(errorOf(broken).find("broken.yaml:"), std::string::npos);
  EXPECT_THROW(readScenario(folder / "missing.yaml"), FileError);
}

TEST(Scenario, StrokesGivenPointByPointArePlacedAtTheObjectsPose) {
  const testing::TemporaryDirectory folder;
  const std::filesystem::path file = folder / "letter-l.yaml";
  writeFileAtomically(
      file,
      circleWith("  shape: circle\n  bounding_box_mm: 160\n  pose: {x_mm: 0, y_mm: 0, yaw_deg: 0}",
                 "  shape: strokes\n  strokes_mm: [[[0, 100], [0, 0], [60, 0]], [[-50, -50], [-50, 50]]]\n"
                 "  pose: {x_mm: 20, y_mm: -10, yaw_deg: 90}"));
  const Scenario scenario = readScenario(file);
  ASSERT_EQ(scenario.strokes.size(), 2u);
  ASSERT_EQ(scenario.strokes[0].size(), 3u);
  // (60, 0) turned by 90 degrees is (0, 60), then moved to the pose.
  EXPECT_NEAR(scenario.strokes[0][2].x(), 0.020, 1e-12);
  EXPECT_NEAR(scenario.strokes[0][2].y(), 0.050, 1e-12);
  EXPECT_NEAR(scenario.pathLength(), 0.100 + 0.060 + 0.100, 1e-12);
  EXPECT_TRUE(scenario.planar);

  writeFileAtomically(file, circleWith("shape: circle", "shape: strokes\n  strokes_mm: [[[0, 0]]]"));
  EXPECT_NE(errorOf(file).find("at least two"), std::string::npos) << errorOf(file);
}

// An object that is not in the repository goes through the whole pipeline like the shipped ones.
TEST(Scenario, AUsersOwnPrintoutIsExploredThroughTheWholePipeline) {
  const testing::TemporaryDirectory folder;
  const std::filesystem::path file = folder / "zigzag.yaml";
  writeFileAtomically(
      file, circleWith("shape: circle\n  bounding_box_mm: 160",
                       "shape: strokes\n  strokes_mm: [[[-60, -40], [-20, 40], [20, -40], [60, 40]]]"));
  Scenario scenario = readScenario(file);
  scenario.duration_s = 6.0;
  sim::SimulatedExploration exploration(scenario, Method::kBest);
  while (exploration.step()) {
  }
  const explore::ExplorationSummary summary = explore::summarize(exploration);
  EXPECT_GT(summary.points, 200u);
  EXPECT_LT(mToMm(summary.simulation->truth.rms_m), 15.0);
}

TEST(Scenario, EveryShippedScenarioReadsThePapersFirst) {
  const std::vector<std::string> names = shippedScenarios();
  ASSERT_GE(names.size(), 9u);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 4),
            (std::vector<std::string>{"circle", "triangle", "grid", "box"}));
  EXPECT_TRUE(std::is_sorted(names.begin() + 4, names.end()));
  for (const std::string& name : names) {
    const Scenario scenario = readScenario(scenarioPath(name));
    EXPECT_EQ(scenario.name, name);
    EXPECT_FALSE(scenario.strokes.empty()) << name;
    // A printout is fitted with its plane, a solid with superquadrics, and the box, touched
    // along its edges alone, as an upright box.
    const shape::ShapeKind expected = name == "box"     ? shape::ShapeKind::kBox
                                      : scenario.planar ? shape::ShapeKind::kPlane
                                                        : shape::ShapeKind::kSuperquadrics;
    EXPECT_EQ(scenario.shape, expected) << name;
  }
  EXPECT_THROW(scenarioPath("teapot"), std::invalid_argument);
}

// Every solid kind stands on the table at its size, with its true surface, and its strokes
// run over that surface.
TEST(Scenario, SolidObjectsStandOnTheTableAndAreTracedOverTheirSurface) {
  const Scenario sphere = parseScenario(solidWith("  kind: sphere\n  radius_mm: 40\n"), "sphere.yaml");
  EXPECT_FALSE(sphere.planar);
  ASSERT_FALSE(sphere.strokes.empty());
  const Vector3 centre(0.0, 0.0, 0.040);
  for (const Stroke& stroke : sphere.strokes) {
    for (const Vector3& p : stroke) EXPECT_NEAR((p - centre).norm(), 0.040, 0.0005);  // the mesh's chords
  }
  for (const Vector3& v : sphere.surface.vertices) EXPECT_GE(v.z(), -1e-9);

  const Scenario cylinder =
      parseScenario(solidWith("  kind: cylinder\n  radius_mm: 30\n  height_mm: 90\n"), "cylinder.yaml");
  bool on_top = false, on_side = false;
  for (const Stroke& stroke : cylinder.strokes) {
    for (const Vector3& p : stroke) {
      const bool top = std::abs(p.z() - 0.090) < 1e-9, side = std::abs(p.head<2>().norm() - 0.030) < 0.0005;
      EXPECT_TRUE(top || side) << p.transpose();
      on_top = on_top || top;
      on_side = on_side || side;
    }
  }
  EXPECT_TRUE(on_top && on_side);

  const Scenario box =
      parseScenario(solidWith("  kind: superquadric\n  size_mm: [50, 30, 20]\n  epsilon: [0.2, 0.2]\n"),
                    "rounded-box.yaml");
  Vector3 low = Vector3::Constant(1.0), high = Vector3::Constant(-1.0);
  for (const Vector3& v : box.surface.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  EXPECT_LT(((high - low) - Vector3(0.100, 0.060, 0.040)).norm(), 1e-6);
  EXPECT_NEAR(low.z(), 0.0, 1e-9);

  const Scenario mug = parseScenario(
      solidWith("  kind: model\n  file: /usr/share/inventor/data/models/household/mug.iv\n  size_mm: 95\n"),
      "mug.yaml");
  low = Vector3::Constant(1.0), high = Vector3::Constant(-1.0);
  for (const Vector3& v : mug.surface.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  EXPECT_NEAR((high - low).maxCoeff(), 0.095, 1e-6);
  EXPECT_GE(mug.strokes.size(), 5u);
  // Its opening is traced inside too: the last three strokes are rings on the inner wall, each
  // point where a ray out from the axis first meets the surface, with more surface beyond it,
  // from below the rim down to at most a finger's reach.
  ASSERT_EQ(mug.inside_strokes, 3u);
  const Vector3 axis = 0.5 * (low + high);
  for (std::size_t k = mug.strokes.size() - 3; k < mug.strokes.size(); ++k) {
    for (const Vector3& p : mug.strokes[k]) {
      EXPECT_LT(p.z(), high.z() - 0.005);
      EXPECT_GT(p.z(), high.z() - 0.066);
      const Vector3 out = Vector3(p.x() - axis.x(), p.y() - axis.y(), 0.0).normalized();
      // The outer strokes pass at least 3 mm farther out in the same direction.
      bool beyond = false;
      for (std::size_t outer = 0; outer + 3 < mug.strokes.size(); ++outer) {
        for (const Vector3& q : mug.strokes[outer]) {
          const Eigen::Vector2d from_axis = (q - axis).head<2>();
          beyond = beyond || (from_axis.normalized().dot(out.head<2>()) > 0.995 &&
                              from_axis.norm() > (p - axis).head<2>().norm() + 0.003);
        }
      }
      EXPECT_TRUE(beyond) << p.transpose();
    }
  }
  EXPECT_EQ(box.inside_strokes, 0u);

  // A model lies on the table with the file's axis `up` pointing up: SGI's banana, drawn
  // standing along y, lies down with its z up.
  const Scenario banana = parseScenario(
      solidWith("  kind: model\n  file: /usr/share/inventor/data/models/food/banana.iv\n  size_mm: 180\n"
                "  up: z\n"),
      "banana.yaml");
  low = Vector3::Constant(1.0), high = Vector3::Constant(-1.0);
  for (const Vector3& v : banana.surface.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  EXPECT_NEAR(std::max(high.x() - low.x(), high.y() - low.y()), 0.180, 1e-6);
  EXPECT_LT(high.z() - low.z(), 0.06);
  EXPECT_NEAR(low.z(), 0.0, 1e-9);
  EXPECT_EQ(banana.inside_strokes, 0u);  // no opening, though its curve leaves its middle empty
}

TEST(Scenario, ASolidThatCannotBeShownOrMadeIsNamed) {
  const testing::TemporaryDirectory folder;
  const struct {
    std::string object, expected;
  } cases[] = {
      {"  kind: superquadric\n  size_mm: [50, 30, 20]\n  epsilon: [0.05, 1]\n", "exponents from 0.1 to 2"},
      {"  kind: superquadric\n  size_mm: [50, 30]\n  epsilon: [1, 1]\n", "size_mm"},
      {"  kind: sphere\n  radius_mm: 180\n", "does not fit in the cameras' view"},
      {"  kind: model\n  file: " + (folder / "missing.iv").string() + "\n  size_mm: 95\n", "missing.iv"},
      {"  kind: model\n  file: " + (folder / "empty.iv").string() + "\n  size_mm: 95\n", "no triangles"},
      {"  kind: teapot\n", "expected contour, box, superquadric, sphere, cylinder or model"},
      {"  kind: model\n  file: /usr/share/inventor/data/models/food/banana.iv\n  size_mm: 180\n  up: w\n",
       "expected x, y, z, -x, -y or -z"},
  };
  writeFileAtomically(folder / "empty.iv", "#Inventor V2.1 ascii\n\nSeparator { PerspectiveCamera {} }\n");
  for (const auto& c : cases) {
    const std::filesystem::path file = folder / "bad.yaml";
    writeFileAtomically(file, solidWith(c.object));
    const std::string message = errorOf(file);
    EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.object << " gave: " << message;
  }
}

// A solid goes through the whole pipeline, to superquadrics measured against its surface.
TEST(Scenario, ASolidIsExploredToAShapeMeasuredAgainstItsSurface) {
  Scenario scenario = readScenario(modelFile("scenarios/sphere.yaml"));
  scenario.duration_s = 12.0;
  scenario.person = hand::PersonSpec::ideal();  // the pipeline's own error, not the person's
  sim::SimulatedExploration exploration(scenario, Method::kBest);
  while (exploration.step()) {
  }
  const explore::ExplorationSummary summary = explore::summarize(exploration);
  ASSERT_TRUE(summary.shape) << summary.shape_error;
  EXPECT_EQ(summary.shape->kind, shape::ShapeKind::kSuperquadrics);
  ASSERT_TRUE(summary.simulation && summary.simulation->shape);
  const explore::ShapeErrors& errors = *summary.simulation->shape;
  // Within the cloud's own error of the true ball, and not everywhere yet after 12 s.
  EXPECT_LT(mToMm(errors.chamfer_m), mToMm(summary.simulation->truth.rms_m) + 5.0);
  EXPECT_GT(errors.coverage, 0.02);
  EXPECT_LT(errors.coverage, 0.6);
}

}  // namespace
}  // namespace hx::sim
