// SPDX-License-Identifier: MIT
// Scenario files: what a user writes is read as documented, and what is wrong in it is named
// with its file and line, and what was expected.
#include "sim/scenario.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "core/units.h"
#include "explore/exploration_summary.h"
#include "sim/simulated_exploration.h"
#include "support/temporary_directory.h"

namespace hx::sim {
namespace {

// The shipped circle with one line replaced.
std::string circleWith(const std::string& from, const std::string& to) {
  std::string text = readFile(modelFile("scenarios/circle.yaml"));
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string errorOf(const std::filesystem::path& file) {
  try {
    readScenario(file);
  } catch (const FileError& error) {
    return error.what();
  }
  return "no error";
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
      {"pace_mm_s: 25", "pace_mm_s: 2", "too slow"},
      {"format: haptic-explorer-scenario 1", "format: something-else 7", "haptic-explorer-scenario 1"},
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

}  // namespace
}  // namespace hx::sim
