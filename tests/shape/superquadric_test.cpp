// SPDX-License-Identifier: MIT
#include "shape/superquadric.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "shape/radial_jacobian.h"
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

// The fit's Jacobian is written out by hand: it must be radialDistanceInFrame() of the turned
// and shifted point, and its derivatives those that central differences of it give.
TEST(Superquadric, TheFitsWrittenOutJacobianIsTheDistancesDerivative) {
  const auto distanceAt = [](const Vector3& p_old, const double* shape, const double* pose) {
    const Vector3 turn(pose[0], pose[1], pose[2]);
    const Matrix3 R = turn.norm() > 0.0 ? Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix()
                                        : Matrix3::Identity();
    const Vector3 q = R.transpose() * (p_old - Vector3(pose[3], pose[4], pose[5]));
    return radialDistanceInFrame(q.x(), q.y(), q.z(), shape, shape + 3);
  };
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> epsilon(0.3, 2.0), size(0.5, 2.5), turn(-1.0, 1.0), shift(-0.2, 0.2),
      reach(0.6, 1.5);
  std::normal_distribution<double> direction;
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    double shape[5] = {size(random), size(random), size(random), epsilon(random), epsilon(random)};
    double pose[6] = {turn(random), turn(random), turn(random), shift(random), shift(random), shift(random)};
    if (trial % 4 == 0) std::fill(pose, pose + 3, 0.0);  // the first step of every M-step
    const Vector3 p_old =
        reach(random) * Vector3(direction(random), direction(random), direction(random)).normalized() * 1.5;
    double d_shape[5], d_pose[6];
    const double distance = radialDistanceAndJacobian(p_old, shape, ShapeMove(pose), d_shape, d_pose);
    ASSERT_NEAR(distance, distanceAt(p_old, shape, pose), 1e-12) << "trial " << trial;
    EXPECT_EQ(radialDistanceAndJacobian(p_old, shape, ShapeMove(pose), nullptr, nullptr), distance);
    const auto central = [&](double* parameter) {
      const double h = 1e-6, kept = *parameter;
      *parameter = kept + h;
      const double above = distanceAt(p_old, shape, pose);
      *parameter = kept - h;
      const double below = distanceAt(p_old, shape, pose);
      *parameter = kept;
      return (above - below) / (2.0 * h);
    };
    for (int k = 0; k < 5; ++k) {
      const double expected = central(&shape[k]);
      EXPECT_NEAR(d_shape[k], expected, 1e-6 * (1.0 + std::abs(expected)))
          << "trial " << trial << " shape " << k;
    }
    for (int k = 0; k < 6; ++k) {
      const double expected = central(&pose[k]);
      EXPECT_NEAR(d_pose[k], expected, 1e-6 * (1.0 + std::abs(expected)))
          << "trial " << trial << " pose " << k;
    }
    ++compared;
  }
  EXPECT_EQ(compared, 200);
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
