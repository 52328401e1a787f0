// SPDX-License-Identifier: MIT
#include "shape/surface_metrics.h"

#include <gtest/gtest.h>

#include "shape/superquadric.h"

namespace hx::shape {
namespace {

TEST(SurfaceMetrics, SamplesAreUniformByArea) {
  // Two squares of areas 1 and 4 in one mesh: four times the samples land on the larger.
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 5}, {2, 0, 5}, {2, 2, 5}, {0, 2, 5}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  const auto samples = sampleSurface(mesh, 20000, 3);
  const auto high =
      std::count_if(samples.begin(), samples.end(), [](const Vector3& p) { return p.z() > 1.0; });
  EXPECT_NEAR(static_cast<double>(high) / 20000.0, 0.8, 0.01);
  for (const Vector3& p : samples) {
    const bool low = std::abs(p.z()) < 1e-12 && p.x() <= 1.0 + 1e-12 && p.y() <= 1.0 + 1e-12;
    const bool top = std::abs(p.z() - 5.0) < 1e-12 && p.x() <= 2.0 + 1e-12 && p.y() <= 2.0 + 1e-12;
    ASSERT_TRUE(low || top) << p.transpose();
  }
}

TEST(SurfaceMetrics, ChamferAndFScoreOfShiftedSurfaces) {
  Superquadric ball;
  ball.size_m = Vector3::Constant(0.05);
  const auto a = sampleSurface(surfaceMesh(ball), 4000, 1);
  EXPECT_DOUBLE_EQ(chamferDistance(a, a), 0.0);
  EXPECT_DOUBLE_EQ(fScore(a, a, 0.005), 1.0);
  // A ball of radius 60 mm around one of 50 mm: every point is 10 mm from the other surface,
  // so the Chamfer distance is 10 mm less the sampling's gaps, and nothing is within 5 mm.
  Superquadric larger = ball;
  larger.size_m = Vector3::Constant(0.06);
  const auto b = sampleSurface(surfaceMesh(larger), 4000, 2);
  EXPECT_NEAR(chamferDistance(a, b), 0.010, 0.0005);
  EXPECT_DOUBLE_EQ(fScore(a, b, 0.005), 0.0);
  EXPECT_GT(fScore(a, b, 0.0125), 0.99);
  EXPECT_DOUBLE_EQ(coverage(a, {}, 0.005), 0.0);
  EXPECT_DOUBLE_EQ(coverage(a, b, 0.0125), 1.0);
  // The surfaces themselves, densely sampled against each other: the gaps hardly count.
  EXPECT_LT(chamferDistance(surfaceMesh(ball), surfaceMesh(ball)), 0.00025);
  EXPECT_NEAR(chamferDistance(surfaceMesh(ball), surfaceMesh(larger)), 0.010, 0.0002);
}

}  // namespace
}  // namespace hx::shape
