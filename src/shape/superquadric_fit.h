// SPDX-License-Identifier: MIT
/// @file One superquadric fitted to a cloud with outliers, by the probabilistic method of EMS
/// (Liu, Wu, Ruan and Chirikjian, CVPR 2022): the points are a Gaussian around the surface
/// plus a uniform share of outliers. The E-step weighs each point by its chance of being on
/// the surface, the M-step refines the shape by weighted least squares of the radial distance
/// (Ceres, the bounds held), and at a local minimum the S-step tries the shapes that look the
/// same from the points (axes swapped, the 45-degree dual) and keeps one that fits better.
#pragma once

#include <optional>
#include <vector>

#include "core/transform.h"
#include "shape/superquadric.h"

namespace hx::shape {

inline constexpr std::size_t kMinSuperquadricPoints = 11;
inline constexpr double kMinEpsilon = 0.1, kMaxEpsilon = 2.0;

/// The plane an object stands on, as a table: its lowest point rests on it and the rest is on
/// the side where normal . p >= offset (the cloud's frame and units).
struct HalfSpace {
  Vector3 normal = Vector3::UnitZ();
  double offset = 0.0;
};

/// How widely a fit without a start looks for its shape.
enum class SuperquadricSearch {
  /// The principal axes in each of their three orders get a few EM steps each; the likeliest
  /// runs to the end. For the many parts a decomposition tries.
  kQuick,
  /// Each order also starts shifted either way along the points' thinnest axis (a partial
  /// view's centre lies behind its points), every start runs to the end on a few hundred of
  /// the points, and the likeliest goes on. Several times slower, and right far more often on
  /// partial views with outliers (docs/shapes.md).
  kThorough,
};

struct SuperquadricFitOptions {
  double outlier_ratio = 0.2;  ///< the prior share of outliers (EMS's w0); 0 trusts every point
  SuperquadricSearch search = SuperquadricSearch::kThorough;
  int max_em_iterations = 20;
  int max_switches = 3;       ///< S-steps tried before the fit may stop
  int solver_iterations = 3;  ///< Levenberg-Marquardt steps of one M-step
  /// Where to start: a previous fit, so that a refit after a few new points stays near it.
  /// The spread starts at the start's own (its points' median squared distance), so that
  /// points far off it (a part that sticks out of it) are outliers from the first step.
  /// Without it the start is the points' principal axes.
  std::optional<Superquadric> start;
  /// What the object stands on: contacts from above and around an object on a table leave
  /// its bottom free, and the table says where it ends.
  std::optional<HalfSpace> support;
  /// Whether the shape rests on the support (its lowest point on the plane), or only keeps to
  /// its side (a mug's handle above the table).
  bool rests_on_support = true;
};

struct SuperquadricFit {
  Superquadric shape;                      ///< in the cloud's frame and units
  std::vector<double> distances_m;         ///< signed radial distance per point
  std::vector<double> inlier_probability;  ///< per point, the E-step's posterior
  double sigma_m = 0.0;                    ///< the fitted spread of the inliers
  int em_iterations = 0, switches = 0;
};

/// Refuses points no superquadric can be fitted to: fewer than kMinSuperquadricPoints, or one
/// that is not finite, saying which.
/// @throws std::invalid_argument
void checkSuperquadricPoints(const std::vector<Vector3>& points);

/// Fits one superquadric. It sees the points only through their centroid and spread, so
/// moving, turning or scaling the cloud (metres or 1e5 mm) moves, turns or scales the fit.
/// @throws std::invalid_argument for fewer than kMinSuperquadricPoints points, a non-finite
///   one, or points on a line or in a plane, saying what to do instead.
SuperquadricFit fitSuperquadric(const std::vector<Vector3>& points,
                                const SuperquadricFitOptions& options = {});

}  // namespace hx::shape
