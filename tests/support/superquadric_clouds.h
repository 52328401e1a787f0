// SPDX-License-Identifier: MIT
/// @file Clouds sampled from known superquadrics, for the fit's tests and benchmark: the whole
/// surface, or EMS's stress case (a partial view, uniform noise, Gaussian outliers).
#pragma once

#include <algorithm>
#include <random>
#include <vector>

#include "shape/superquadric.h"
#include "shape/surface_metrics.h"

namespace hx::testing {

struct SampledCloud {
  shape::Superquadric truth;
  std::vector<Vector3> points;
  std::vector<bool> outlier;  ///< per point
};

/// A superquadric with exponents in [0.1, 2], semi-axes in [0.5, 2.5] (within 5x of each
/// other), any orientation, near the origin.
inline shape::Superquadric randomSuperquadric(std::mt19937_64& random) {
  std::uniform_real_distribution<double> epsilon(0.1, 2.0), size(0.5, 2.5), shift(-0.1, 0.1);
  shape::Superquadric sq;
  sq.epsilon = Eigen::Vector2d(epsilon(random), epsilon(random));
  sq.size_m = Vector3(size(random), size(random), size(random));
  std::normal_distribution<double> normal;
  sq.T_cloud_sq.linear() = Quaternion(normal(random), normal(random), normal(random), normal(random))
                               .normalized()
                               .toRotationMatrix();
  sq.T_cloud_sq.translation() = Vector3(shift(random), shift(random), shift(random));
  return sq;
}

/// `count` points spread over the whole surface.
inline std::vector<Vector3> surfacePoints(const shape::Superquadric& sq, std::size_t count,
                                          std::uint64_t seed) {
  return shape::sampleSurface(shape::surfaceMesh(sq, 64), count, seed);
}

/// EMS's stress case: the `visible` share of `count` surface points nearest to one of them (a
/// partial view), each coordinate moved by uniform noise of `noise` times the smallest
/// semi-axis (peak to peak), and `outliers` times as many points again from a Gaussian of the
/// largest semi-axis around the centre.
inline SampledCloud stressCloud(const shape::Superquadric& truth, std::size_t count, double visible,
                                double noise, double outliers, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<Vector3> surface = surfacePoints(truth, count, seed);
  const Vector3 seen_from =
      surface[std::uniform_int_distribution<std::size_t>(0, surface.size() - 1)(random)];
  std::sort(surface.begin(), surface.end(), [&](const Vector3& a, const Vector3& b) {
    return (a - seen_from).squaredNorm() < (b - seen_from).squaredNorm();
  });
  surface.resize(static_cast<std::size_t>(visible * static_cast<double>(surface.size())));
  SampledCloud cloud{truth, {}, {}};
  const double amplitude = noise * truth.size_m.minCoeff();
  std::uniform_real_distribution<double> jitter(-amplitude / 2.0, amplitude / 2.0);
  for (const Vector3& p : surface) {
    cloud.points.push_back(p + Vector3(jitter(random), jitter(random), jitter(random)));
    cloud.outlier.push_back(false);
  }
  std::normal_distribution<double> spread(0.0, truth.size_m.maxCoeff());
  const auto extra = static_cast<std::size_t>(outliers * static_cast<double>(surface.size()));
  for (std::size_t i = 0; i < extra; ++i) {
    cloud.points.push_back(truth.T_cloud_sq.translation() +
                           Vector3(spread(random), spread(random), spread(random)));
    cloud.outlier.push_back(true);
  }
  return cloud;
}

/// The Chamfer distance between two superquadrics' surfaces.
inline double surfaceChamfer(const shape::Superquadric& a, const shape::Superquadric& b) {
  return shape::chamferDistance(shape::surfaceMesh(a, 64), shape::surfaceMesh(b, 64), 3000);
}

/// A cup standing on the table: a cylinder 80 mm across and 100 mm high, hollowed by one 64 mm
/// across from 15 mm up and open at the top, its walls 8 mm thick.
struct Cup {
  shape::Superquadric body, hollow;
  Cup() {
    body.size_m = Vector3(0.04, 0.04, 0.05);
    body.epsilon = Eigen::Vector2d(0.1, 1.0);
    body.T_cloud_sq.translation() = Vector3(0.0, 0.0, 0.05);
    hollow.size_m = Vector3(0.032, 0.032, 0.05);
    hollow.epsilon = Eigen::Vector2d(0.1, 1.0);
    hollow.T_cloud_sq.translation() = Vector3(0.0, 0.0, 0.065);
  }
  /// Its surface, sampled: the body's outside the hollow, the hollow's inside the body.
  std::vector<Vector3> surface(std::size_t count, std::uint64_t seed) const {
    std::vector<Vector3> points;
    for (const Vector3& p : surfacePoints(body, count, seed))
      if (shape::insideOutside(hollow, p) >= 1.0) points.push_back(p);
    for (const Vector3& p : surfacePoints(hollow, count, seed + 1))
      if (shape::insideOutside(body, p) < 1.0) points.push_back(p);
    return points;
  }
  /// Contacts on it, as touches from around and above give them: not its underside, nor the
  /// hollow's top 5 mm, each moved by Gaussian scatter of `sd_m` per coordinate.
  std::vector<Vector3> contacts(std::size_t count, double sd_m, std::uint64_t seed) const {
    std::vector<Vector3> points;
    std::mt19937_64 random(seed);
    std::normal_distribution<double> scatter(0.0, sd_m);
    for (const Vector3& p : surface(count, seed)) {
      if (p.z() < 0.002 || (p.head<2>().norm() < 0.0325 && p.z() > 0.095)) continue;
      points.push_back(p + Vector3(scatter(random), scatter(random), scatter(random)));
    }
    return points;
  }
};

}  // namespace hx::testing
