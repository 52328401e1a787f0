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

}  // namespace hx::testing
