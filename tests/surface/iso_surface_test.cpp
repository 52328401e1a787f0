// SPDX-License-Identifier: MIT
// The iso-surface of a sampled function: a sphere's distance function gives back the sphere,
// closed and facing out; what is unknown is left out, and a wrong grid is refused.
#include "surface/iso_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace hx::surface {
namespace {

ScalarGrid sphereDistance(const Vector3& centre, double radius, int corners) {
  const double half = 0.08;
  ScalarGrid grid =
      ScalarGrid::over(Vector3::Constant(-half), 2.0 * half / (corners - 1), {corners, corners, corners});
  for (int k = 0; k < corners; ++k)
    for (int j = 0; j < corners; ++j)
      for (int i = 0; i < corners; ++i)
        grid.values[grid.index(i, j, k)] = (grid.point(i, j, k) - centre).norm() - radius;
  return grid;
}

// Each undirected edge and how many triangles use it.
std::map<std::pair<std::uint32_t, std::uint32_t>, int> edgeUses(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) ++uses[std::minmax(t[e], t[(e + 1) % 3])];
  return uses;
}

TEST(IsoSurface, ASpheresDistanceFunctionGivesTheSphereClosedAndFacingOut) {
  const Vector3 centre(0.004, -0.003, 0.002);
  const double radius = 0.05;
  const ScalarGrid grid = sphereDistance(centre, radius, 64);
  const TriangleMesh mesh = isoSurface(grid);
  ASSERT_GT(mesh.triangles.size(), 1000u);
  for (const Vector3& v : mesh.vertices) ASSERT_NEAR((v - centre).norm(), radius, 0.05 * grid.spacing);
  EXPECT_NEAR(mesh.area(), 4.0 * std::numbers::pi * radius * radius,
              0.01 * 4.0 * std::numbers::pi * radius * radius);
  for (const auto& [edge, uses] : edgeUses(mesh)) ASSERT_EQ(uses, 2) << "an open or torn edge";
  // Facing out: the signed volume is the sphere's, not its negative.
  double volume = 0.0;
  for (const auto& t : mesh.triangles)
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  const double sphere = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  EXPECT_NEAR(volume, sphere, 0.01 * sphere);
}

TEST(IsoSurface, UnknownCornersLeaveTheirCubesOutAndAWrongGridIsRefused) {
  ScalarGrid grid = sphereDistance(Vector3::Zero(), 0.05, 33);
  // The half x > 0 unknown: only the other half is meshed.
  for (int k = 0; k < grid.size[2]; ++k)
    for (int j = 0; j < grid.size[1]; ++j)
      for (int i = 17; i < grid.size[0]; ++i)
        grid.values[grid.index(i, j, k)] = std::numeric_limits<double>::quiet_NaN();
  const TriangleMesh half = isoSurface(grid);
  ASSERT_FALSE(half.triangles.empty());
  for (const Vector3& v : half.vertices) EXPECT_LE(v.x(), grid.point(16, 0, 0).x() + 1e-12);
  EXPECT_NEAR(half.area(), 2.0 * std::numbers::pi * 0.05 * 0.05, 0.05 * 2.0 * std::numbers::pi * 0.05 * 0.05);

  grid.values.pop_back();
  EXPECT_THROW(isoSurface(grid), std::invalid_argument);
  EXPECT_TRUE(isoSurface(ScalarGrid{}).triangles.empty()) << "an empty grid has no surface";
}

}  // namespace
}  // namespace hx::surface
