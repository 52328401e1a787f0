// SPDX-License-Identifier: MIT
// 3D objects on the table: SGI's sample models (Debian's inventor-data) read through Coin,
// placed, and taken apart into superquadrics from points on their true surfaces.
#include "sim/table_object.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "shape/decomposition.h"
#include "shape/surface_metrics.h"
#include "sim/scenario.h"
#include "support/temporary_directory.h"
#include "support/traced_mug.h"

namespace hx::sim {
namespace {

const std::filesystem::path kModels = "/usr/share/inventor/data/models";

std::string errorOf(const std::filesystem::path& file) {
  try {
    modelOnTable(file, 0.1, {});
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(TableObject, AModelStandsOnTheTableAtItsSize) {
  const TriangleMesh mug = modelOnTable(kModels / "household/mug.iv", 0.095, {0.05, -0.02, 0.0});
  ASSERT_GT(mug.triangles.size(), 500u);
  Vector3 low = Vector3::Constant(1e9), high = Vector3::Constant(-1e9);
  for (const Vector3& v : mug.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  EXPECT_NEAR(low.z(), 0.0, 1e-9);
  EXPECT_NEAR((high - low).maxCoeff(), 0.095, 1e-9);
  // Stood up (Inventor's y is its up): as tall as its body is wide, the handle reaching out.
  EXPECT_NEAR(high.z(), 0.071, 0.002) << "extent " << (high - low).transpose();
  EXPECT_NEAR(0.5 * (low.x() + high.x()), 0.05, 1e-9);
}

TEST(TableObject, UnreadableModelsAndModelsWithoutSurfacesAreNamed) {
  const testing::TemporaryDirectory folder;
  writeFileAtomically(folder / "broken.iv", "#Inventor V2.1 ascii\nSeparator { Cube { width 1 \n");
  EXPECT_NE(errorOf(folder / "broken.iv").find("broken.iv"), std::string::npos);
  writeFileAtomically(
      folder / "lines.iv",
      "#Inventor V2.1 ascii\nSeparator { Coordinate3 { point [0 0 0, 1 0 0] } LineSet { } }\n");
  const std::string lines = errorOf(folder / "lines.iv");
  EXPECT_NE(lines.find("lines.iv"), std::string::npos) << lines;
  EXPECT_NE(lines.find("no triangles"), std::string::npos) << lines;
}

// The shape figures' premise: points on a real object's surface, as touches give them,
// decompose into at most five superquadrics with an F-score of 0.8 at 5 mm, measured on the
// fit's surface. The mug's inside is a cavity taken out of its body.
TEST(TableObject, RealObjectsDecomposeIntoFewSuperquadrics) {
  for (const auto& [model, size_m] :
       {std::pair{"food/pear.iv", 0.09}, {"food/banana.iv", 0.18}, {"household/mug.iv", 0.095}}) {
    const TriangleMesh truth = modelOnTable(kModels / model, size_m, {});
    // The contacts: the surface a fingertip reaches, not the underside on the table.
    std::vector<Vector3> contacts;
    for (const Vector3& p : shape::sampleSurface(truth, 2500, 5)) {
      if (p.z() > 0.002) contacts.push_back(p);
    }
    const shape::ShapeFit fit = shape::decompose(contacts);
    const double f =
        shape::fScore(fit.outerSurfaceSamples(20000, 6), shape::sampleSurface(truth, 20000, 7), 0.005);
    EXPECT_LE(fit.primitives.size(), 5u) << model;
    EXPECT_GE(f, 0.8) << model << ": " << fit.primitives.size() << " parts, RMS " << fit.rms_m;
    const bool hollow = std::any_of(fit.primitives.begin(), fit.primitives.end(),
                                    [](const shape::Primitive& primitive) { return primitive.cavity; });
    EXPECT_EQ(hollow, std::string(model) == "household/mug.iv") << model;
    std::cout << model << ": F-score " << f << ", " << fit.primitives.size() << " superquadrics, RMS "
              << 1000 * fit.rms_m << " mm\n";
  }
}

// The mug as the simulated operator traces it (its rings, its handle's flanks, its inside),
// each stroke's true points 1 mm apart: its body, its handle and its hollow.
TEST(TableObject, AMugTracedAsTheOperatorDoesIsItsBodyHandleAndHollow) {
  const Scenario mug = readScenario(modelFile("scenarios/mug.yaml"));
  const std::vector<Vector3> contacts = testing::pointsAlong(mug.strokes, 0.001);
  shape::DecompositionOptions on_table;
  on_table.support = shape::HalfSpace{Vector3::UnitZ(), 0.0};
  const shape::ShapeFit fit = shape::decompose(contacts, on_table);
  EXPECT_LE(fit.primitives.size(), 5u);
  EXPECT_TRUE(testing::hasCavity(fit));
  // Its handle is a part of its own: one solid holds most of the handle's contacts, and little else.
  std::string counts;
  EXPECT_TRUE(testing::hasHandlePart(fit, contacts, &counts)) << counts;
  const double f =
      shape::fScore(fit.outerSurfaceSamples(20000, 6), shape::sampleSurface(mug.surface, 20000, 7), 0.005);
  EXPECT_GE(f, 0.8);
  std::cout << "mug traced: " << counts << ", F-score " << f << "\n";
}

}  // namespace
}  // namespace hx::sim
