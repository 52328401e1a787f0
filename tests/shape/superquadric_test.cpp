// SPDX-License-Identifier: MIT
#include "shape/superquadric.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "support/superquadric_clouds.h"

namespace hx::shape {
namespace {

/// The volume a closed, outward-facing mesh encloses (the divergence theorem).
double enclosedVolume(const TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles) {
    six_volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return six_volume / 6.0;
}

TEST(Superquadric, MeshVerticesLieOnTheSurface) {
  std::mt19937_64 random(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Superquadric sq = testing::randomSuperquadric(random);
    for (const Vector3& v : surfaceMesh(sq, 24).vertices) {
      EXPECT_NEAR(insideOutside(sq, v), 1.0, 1e-9);
      EXPECT_NEAR(radialDistance(sq, v), 0.0, 1e-9);
    }
  }
}

TEST(Superquadric, RadialDistanceIsExactForASphereAndSignedOutsidePositive) {
  Superquadric sphere;
  sphere.size_m = Vector3::Constant(0.05);
  sphere.T_cloud_sq.translation() = Vector3(1.0, 2.0, 3.0);
  EXPECT_NEAR(radialDistance(sphere, Vector3(1.0, 2.0, 3.08)), 0.03, 1e-12);
  EXPECT_NEAR(radialDistance(sphere, Vector3(1.02, 2.0, 3.0)), -0.03, 1e-12);
  // Far points and small exponents overflow a direct power: the logarithms keep it finite.
  Superquadric box = sphere;
  box.epsilon = Eigen::Vector2d(0.1, 0.1);
  EXPECT_NEAR(radialDistance(box, Vector3(1.0, 2.0, 1003.0)), 1000.0 - 0.05, 1e-6);
}

TEST(Superquadric, MeshFacesOutwardAndEnclosesTheClosedFormVolume) {
  std::mt19937_64 random(4);
  for (int trial = 0; trial < 20; ++trial) {
    Superquadric sq = testing::randomSuperquadric(random);
    // The mesh is a polyhedron inside the surface: close to, and below, the true volume.
    const double meshed = enclosedVolume(surfaceMesh(sq, 96));
    EXPECT_GT(meshed, 0.0);
    EXPECT_NEAR(meshed / volume(sq), 1.0, 0.02) << "e = " << sq.epsilon.transpose();
  }
  Superquadric ball;
  EXPECT_NEAR(volume(ball), 4.0 / 3.0 * std::numbers::pi, 1e-12);
}

}  // namespace
}  // namespace hx::shape
