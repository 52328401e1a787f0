// SPDX-License-Identifier: MIT
// The Gaussian-process surface knows what it was told and no more: a surface sampled densely
// is certain on it and uncertain away from it; free space lowers the uncertainty where a
// finger passed; contacts in one place leave the rest unknown; and its mean's zero level is
// the surface touched.
#include "surface/gp_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace hx::surface {
namespace {

// The plane z = 0 over a 10 cm square, touched every 5 mm with 1 mm of noise, normal up.
GpSurface touchedPlane(double spacing_m = 0.005, bool with_normals = true) {
  GpSurface surface;
  std::mt19937_64 random(11);
  std::normal_distribution<double> noise(0.0, 0.001);
  for (double x = -0.05; x <= 0.05 + 1e-9; x += spacing_m)
    for (double y = -0.05; y <= 0.05 + 1e-9; y += spacing_m)
      surface.addContact(Vector3(x, y, noise(random)), 0.001,
                         with_normals ? std::optional<Vector3>(Vector3::UnitZ()) : std::nullopt);
  return surface;
}

TEST(GpSurface, ASurfaceSampledDenselyIsCertainOnItAndUncertainAwayFromIt) {
  const GpSurface surface = touchedPlane();
  const double prior_sd = surface.options().prior_sd_m;
  for (const Vector3& on : {Vector3(0.0, 0.0, 0.0), Vector3(0.021, -0.033, 0.0), Vector3(-0.04, 0.04, 0.0)}) {
    const SurfacePrediction p = surface.predict(on);
    EXPECT_LT(std::abs(p.mean_m), 0.0015) << on.transpose() << ": on the plane f is about 0";
    EXPECT_LT(p.sd_m(), 0.2 * prior_sd) << on.transpose();
  }
  // Above it f grows with the distance, below it is negative: the normals' pseudo points.
  EXPECT_GT(surface.predict(Vector3(0.0, 0.0, 0.005)).mean_m, 0.003);
  EXPECT_LT(surface.predict(Vector3(0.0, 0.0, -0.005)).mean_m, -0.003);
  // Far from every contact the prior comes back: f as unknown as before anything was touched.
  for (const Vector3& away : {Vector3(0.0, 0.0, 0.08), Vector3(0.2, 0.0, 0.0), Vector3(0.0, 0.13, 0.02)}) {
    const SurfacePrediction p = surface.predict(away);
    EXPECT_GT(p.sd_m(), 0.9 * prior_sd) << away.transpose();
    EXPECT_NEAR(p.mean_m, surface.options().prior_mean_m, 0.1 * prior_sd) << away.transpose();
  }
  EXPECT_GT(surface.contactsKept(), 400u);
}

TEST(GpSurface, FreeSpaceLowersTheUncertaintyWhereAFingerPassed) {
  GpSurface surface = touchedPlane();
  const Vector3 passed(0.03, 0.0, 0.04), elsewhere(-0.03, 0.0, 0.04);
  const double before_passed = surface.predict(passed).variance_m2;
  const double before_elsewhere = surface.predict(elsewhere).variance_m2;
  EXPECT_NEAR(before_passed, before_elsewhere, 0.05 * before_passed) << "the same before the pass";
  // The finger came down at x = 3 cm, from 8 cm to 3 cm above the plane.
  for (double z = 0.08; z >= 0.03; z -= 0.005) surface.addFreeSpace(Vector3(0.03, 0.0, z));
  EXPECT_LT(surface.predict(passed).variance_m2, 0.5 * before_passed);
  EXPECT_GT(surface.predict(elsewhere).variance_m2, 0.9 * before_elsewhere) << "6 cm away, still unknown";
  EXPECT_GT(surface.predict(passed).mean_m, 0.0) << "free space is outside";
}

TEST(GpSurface, ContactsInOnePlaceLeaveTheRestUnknownAndNoneLeaveThePrior) {
  GpSurface empty;
  const SurfacePrediction nothing = empty.predict(Vector3(0.1, 0.2, 0.3));
  EXPECT_EQ(nothing.mean_m, empty.options().prior_mean_m);
  EXPECT_EQ(nothing.variance_m2, std::pow(empty.options().prior_sd_m, 2));

  GpSurface one_place;
  std::mt19937_64 random(5);
  std::normal_distribution<double> noise(0.0, 0.0005);
  for (int i = 0; i < 200; ++i)
    one_place.addContact(Vector3(noise(random), noise(random), noise(random)), 0.001, Vector3::UnitZ());
  EXPECT_LT(one_place.contactsKept(), 20u) << "touches in one place are merged";
  EXPECT_EQ(one_place.contactsKept() + one_place.contactsMerged(), 200u);
  EXPECT_LT(one_place.predict(Vector3::Zero()).sd_m(), 0.3 * one_place.options().prior_sd_m);
  EXPECT_GT(one_place.predict(Vector3(0.05, 0.0, 0.0)).sd_m(), 0.9 * one_place.options().prior_sd_m)
      << "5 cm beside the touches the surface is unknown";
}

TEST(GpSurface, TheMeansZeroLevelIsTheSurfaceTouched) {
  // A sphere of 4 cm touched all over, normals outward; its mesh must be the sphere.
  GpSurface surface;
  const double radius = 0.04;
  std::mt19937_64 random(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < 800; ++i) {
    const Vector3 n = Vector3(normal(random), normal(random), normal(random)).normalized();
    surface.addContact(radius * n, 0.0005, n);
  }
  ScalarGrid grid = ScalarGrid::over(Vector3::Constant(-0.06), 0.12 / 47, {48, 48, 48});
  surface.sampleMean(grid);
  // The grid is refined only near the level and the mean reads only near observations: each
  // known corner still has the side of the level that the whole process gives it.
  int known = 0;
  double worst_near_level = 0.0;
  for (int k = 0; k < grid.size[2]; ++k) {
    for (int j = 0; j < grid.size[1]; ++j) {
      for (int i = 0; i < grid.size[0]; ++i) {
        const double sampled = grid.values[grid.index(i, j, k)];
        if (std::isnan(sampled)) continue;
        ++known;
        const double whole = surface.predict(grid.point(i, j, k)).mean_m;
        ASSERT_EQ(sampled > 0.0, whole > 0.0)
            << i << " " << j << " " << k << ": " << sampled << " vs " << whole;
        if (std::abs(whole) < 0.002) worst_near_level = std::max(worst_near_level, std::abs(sampled - whole));
      }
    }
  }
  EXPECT_GT(known, 5000);
  EXPECT_LT(worst_near_level, 2e-4) << "within 2 mm of the level, the mean as the whole process gives it";
  EXPECT_TRUE(std::isnan(grid.values[grid.index(24, 24, 24)]))
      << "the sphere's centre, far from every contact, is unknown";
  const TriangleMesh mesh = isoSurface(grid);
  ASSERT_GT(mesh.triangles.size(), 500u);
  double sum_squares = 0.0;
  for (const Vector3& v : mesh.vertices) sum_squares += std::pow(v.norm() - radius, 2);
  EXPECT_LT(std::sqrt(sum_squares / static_cast<double>(mesh.vertices.size())), 0.001)
      << "RMS from the sphere";
  EXPECT_NEAR(mesh.area(), 4.0 * std::numbers::pi * radius * radius,
              0.1 * 4.0 * std::numbers::pi * radius * radius);
}

}  // namespace
}  // namespace hx::surface
