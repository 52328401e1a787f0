// SPDX-License-Identifier: MIT
#include "shape/superquadric_fit.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/number_text.h"
#include "shape/radial_jacobian.h"

namespace hx::shape {
namespace {

constexpr std::string_view kWhere = "hx::shape::fitSuperquadric()";

/// The cloud moved to its centroid and divided by its RMS radius: the fit works on points of
/// unit spread whatever their frame and units, and its bounds and tolerances mean the same.
struct NormalizedCloud {
  Vector3 centroid = Vector3::Zero();
  double scale = 1.0;
  std::vector<Vector3> points;
};

NormalizedCloud normalize(const std::vector<Vector3>& points) {
  NormalizedCloud cloud;
  for (const Vector3& p : points) cloud.centroid += p;
  cloud.centroid /= static_cast<double>(points.size());
  double sum_squares = 0.0;
  for (const Vector3& p : points) sum_squares += (p - cloud.centroid).squaredNorm();
  cloud.scale = std::sqrt(sum_squares / static_cast<double>(points.size()));
  cloud.points.reserve(points.size());
  for (const Vector3& p : points) cloud.points.push_back((p - cloud.centroid) / cloud.scale);
  return cloud;
}

/// The principal axes, largest spread first, after checking the points span a volume.
Eigen::SelfAdjointEigenSolver<Matrix3> principalAxes(const std::vector<Vector3>& points) {
  Matrix3 scatter = Matrix3::Zero();
  for (const Vector3& p : points) scatter += p * p.transpose();
  Eigen::SelfAdjointEigenSolver<Matrix3> solver(scatter / static_cast<double>(points.size()));
  const Vector3 spread = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  // One part in a thousand: a sheet of paper against the page it is printed on.
  if (spread[1] < 1e-3 * spread[2]) {
    throwInvalidArgument(kWhere, "the points lie on a line: a superquadric needs points around a 3D object");
  }
  if (spread[0] < 1e-3 * spread[2]) {
    throwInvalidArgument(kWhere, "the points lie in a plane (their thinnest spread is " +
                                     generalText(spread[0] / spread[2], 2) +
                                     " of their widest): a superquadric needs points around a 3D object; "
                                     "fit a plane instead");
  }
  return solver;
}

/// The weighted radial distances of the points, for Ceres, as one block with their Jacobian
/// written out (radial_jacobian.h): the shape block is (a1, a2, a3, e1, e2), the pose block a
/// small turn (angle-axis) and shift of the shape from where it was.
class RadialDistances final : public ceres::CostFunction {
 public:
  RadialDistances(std::vector<Vector3> points, std::vector<double> weights)
      : points_(std::move(points)), weights_(std::move(weights)) {
    set_num_residuals(static_cast<int>(points_.size()));
    *mutable_parameter_block_sizes() = {5, 6};
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const ShapeMove move(parameters[1]);
    for (std::size_t i = 0; i < points_.size(); ++i) {
      double* d_shape = jacobians != nullptr && jacobians[0] != nullptr ? jacobians[0] + 5 * i : nullptr;
      double* d_pose = jacobians != nullptr && jacobians[1] != nullptr ? jacobians[1] + 6 * i : nullptr;
      residuals[i] =
          weights_[i] * radialDistanceAndJacobian(points_[i], parameters[0], move, d_shape, d_pose);
      for (int k = 0; d_shape != nullptr && k < 5; ++k) d_shape[k] *= weights_[i];
      for (int k = 0; d_pose != nullptr && k < 6; ++k) d_pose[k] *= weights_[i];
    }
    return true;
  }

 private:
  std::vector<Vector3> points_;  ///< in the shape's frame before this M-step
  std::vector<double> weights_;  ///< the square roots of their inlier probabilities
};

/// How far the shape's lowest point is off the plane it stands on, for Ceres: the lowest of
/// its points at a grid of directions (eta, omega) of its parametrization, which move with its
/// sizes, exponents and pose. Zero when it rests on the plane; negative below it.
struct SupportResidual {
  static constexpr int kLatitudes = 8, kLongitudes = 8;
  Vector3 normal;  ///< the plane in the shape's frame before this M-step
  double offset;
  double weight;
  bool rests;  ///< else it only keeps above the plane

  template <typename T>
  static T signedPower(double base, const T& exponent) {
    return T(base < 0.0 ? -1.0 : 1.0) * ceres::exp(exponent * T(std::log(std::abs(base))));
  }

  template <typename T>
  bool operator()(const T* shape, const T* pose, T* residual) const {
    // Latitudes from close to the poles (where a round shape's lowest point is) to the
    // equator, none on an axis, where a signed power has no derivative.
    static constexpr std::array<double, kLatitudes> kEta{-1.56, -1.3, -0.9, -0.35, 0.35, 0.9, 1.3, 1.56};
    std::optional<T> lowest;
    for (double eta : kEta) {
      const T across = signedPower(std::cos(eta), shape[3]);
      const T up = shape[2] * signedPower(std::sin(eta), shape[3]);
      for (int j = 0; j < kLongitudes; ++j) {
        const double omega = std::numbers::pi * (-1.0 + 2.0 * (j + 0.5) / kLongitudes);
        const T local[3] = {shape[0] * across * signedPower(std::cos(omega), shape[4]),
                            shape[1] * across * signedPower(std::sin(omega), shape[4]), up};
        T turned[3];
        ceres::AngleAxisRotatePoint(pose, local, turned);
        const T height = T(normal.x()) * (turned[0] + pose[3]) + T(normal.y()) * (turned[1] + pose[4]) +
                         T(normal.z()) * (turned[2] + pose[5]) - T(offset);
        if (!lowest || height < *lowest) lowest = height;
      }
    }
    residual[0] = rests || *lowest < T(0.0) ? T(weight) * *lowest : T(0.0);
    return true;
  }
};

std::vector<double> distancesTo(const Superquadric& sq, const std::vector<Vector3>& points) {
  std::vector<double> d;
  d.reserve(points.size());
  const Transform3 T_sq_cloud = sq.T_cloud_sq.inverse();
  for (const Vector3& p : points) {
    const Vector3 local = T_sq_cloud * p;
    d.push_back(radialDistanceInFrame(local.x(), local.y(), local.z(), sq.size_m.data(), sq.epsilon.data()));
  }
  return d;
}

double weightedCost(const std::vector<double>& distances, const std::vector<double>& weights) {
  double cost = 0.0;
  for (std::size_t i = 0; i < distances.size(); ++i) cost += weights[i] * distances[i] * distances[i];
  return cost;
}

/// The E-step: the posterior of each point being on the surface rather than an outlier
/// spread uniformly over `outlier_volume`.
std::vector<double> inlierProbabilities(const std::vector<double>& distances, double sigma2,
                                        double outlier_ratio, double outlier_volume) {
  std::vector<double> p(distances.size(), 1.0);
  if (outlier_ratio <= 0.0) return p;
  const double gaussian_peak = std::pow(2.0 * std::numbers::pi * sigma2, -1.5);
  const double outlier_density = outlier_ratio / outlier_volume / (gaussian_peak * (1.0 - outlier_ratio));
  for (std::size_t i = 0; i < distances.size(); ++i) {
    const double on_surface = std::exp(-distances[i] * distances[i] / (2.0 * sigma2));
    p[i] = on_surface / (outlier_density + on_surface);
  }
  return p;
}

struct Bounds {
  double size_low, size_high, shift;
  std::optional<HalfSpace> support;  ///< in the normalised cloud's frame
  bool rests = true;
};

/// The M-step: a few Levenberg-Marquardt steps on the weighted radial distances, from `sq`.
/// Returns the refined shape; the bounds hold throughout.
Superquadric refine(const Superquadric& sq, const std::vector<Vector3>& points,
                    const std::vector<double>& weights, const Bounds& bounds, int iterations) {
  double shape[5] = {sq.size_m.x(), sq.size_m.y(), sq.size_m.z(), sq.epsilon[0], sq.epsilon[1]};
  for (int i = 0; i < 3; ++i) shape[i] = std::clamp(shape[i], bounds.size_low, bounds.size_high);
  for (int i = 3; i < 5; ++i) shape[i] = std::clamp(shape[i], kMinEpsilon, kMaxEpsilon);
  double pose[6] = {0, 0, 0, 0, 0, 0};
  const Transform3 T_sq_cloud = sq.T_cloud_sq.inverse();
  std::vector<Vector3> counted;
  std::vector<double> root_weights;
  for (std::size_t i = 0; i < points.size(); ++i) {
    // A point that is surely an outlier adds nothing but work.
    if (weights[i] < 1e-6) continue;
    counted.push_back(T_sq_cloud * points[i]);
    root_weights.push_back(std::sqrt(weights[i]));
  }
  if (counted.empty()) return sq;
  ceres::Problem problem;
  problem.AddResidualBlock(new RadialDistances(std::move(counted), std::move(root_weights)), nullptr, shape,
                           pose);
  if (bounds.support) {
    // As heavy as the data, so that the shape rests on the plane rather than near it.
    const Vector3 normal = sq.T_cloud_sq.linear().transpose() * bounds.support->normal;
    const double offset = bounds.support->offset - bounds.support->normal.dot(sq.T_cloud_sq.translation());
    const double weight = std::sqrt(std::max(std::accumulate(weights.begin(), weights.end(), 0.0), 1.0));
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<SupportResidual, 1, 5, 6>(
                                 new SupportResidual{normal, offset, weight, bounds.rests}),
                             nullptr, shape, pose);
  }
  for (int i = 0; i < 3; ++i) {
    problem.SetParameterLowerBound(shape, i, bounds.size_low);
    problem.SetParameterUpperBound(shape, i, bounds.size_high);
    problem.SetParameterLowerBound(pose, 3 + i, -bounds.shift);
    problem.SetParameterUpperBound(pose, 3 + i, bounds.shift);
  }
  for (int i = 3; i < 5; ++i) {
    problem.SetParameterLowerBound(shape, i, kMinEpsilon);
    problem.SetParameterUpperBound(shape, i, kMaxEpsilon);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  Superquadric refined;
  refined.size_m = Vector3(shape[0], shape[1], shape[2]);
  refined.epsilon = Eigen::Vector2d(shape[3], shape[4]);
  const Vector3 turn(pose[0], pose[1], pose[2]);
  Transform3 T_old_new = Transform3::Identity();
  if (turn.norm() > 0.0)
    T_old_new.linear() = Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix();
  T_old_new.translation() = Vector3(pose[3], pose[4], pose[5]);
  refined.T_cloud_sq = sq.T_cloud_sq * T_old_new;
  return refined;
}

/// The axes taken in another order: the same points seen as a shape whose long axis is z.
Superquadric withAxesCycled(const Superquadric& sq, int by) {
  Superquadric cycled = sq;
  Matrix3 R = sq.T_cloud_sq.linear();
  Matrix3 turned;
  for (int i = 0; i < 3; ++i) {
    turned.col(i) = R.col((i + by) % 3);
    cycled.size_m[i] = sq.size_m[(i + by) % 3];
  }
  cycled.T_cloud_sq.linear() = turned;
  cycled.epsilon = Eigen::Vector2d(sq.epsilon[1], sq.epsilon[0]);
  return cycled;
}

/// EMS's dual: a superellipse of exponent e around z looks like one of 2 - e turned by 45
/// degrees, with its sizes scaled to keep the same reach.
Superquadric dualAroundZ(const Superquadric& sq) {
  Superquadric dual = sq;
  const double e2 = sq.epsilon[1];
  const double smaller = std::min(sq.size_m.x(), sq.size_m.y());
  const double reach = e2 <= 1.0 ? ((1.0 - std::numbers::sqrt2) * e2 + std::numbers::sqrt2)
                                 : ((std::numbers::sqrt2 / 2.0 - 1.0) * e2 + 2.0 - std::numbers::sqrt2 / 2.0);
  dual.size_m.x() = dual.size_m.y() = reach * smaller;
  dual.epsilon[1] = 2.0 - e2;
  dual.T_cloud_sq.linear() =
      sq.T_cloud_sq.linear() * Eigen::AngleAxisd(std::numbers::pi / 4.0, Vector3::UnitZ()).toRotationMatrix();
  return dual;
}

std::vector<Superquadric> similarShapes(const Superquadric& sq) {
  std::vector<Superquadric> candidates;
  for (int by = 0; by < 3; ++by) {
    const Superquadric cycled = withAxesCycled(sq, by);
    if (by > 0) candidates.push_back(cycled);
    const double ratio = cycled.size_m.x() / cycled.size_m.y();
    if (ratio > 0.6 && ratio < 1.4) candidates.push_back(dualAroundZ(cycled));
  }
  return candidates;
}

/// The start: the principal axes, largest first, the median reach along each as the size.
Superquadric startFromAxes(const std::vector<Vector3>& points) {
  const auto axes = principalAxes(points);
  Matrix3 R;
  R.col(0) = axes.eigenvectors().col(2);
  R.col(1) = axes.eigenvectors().col(1);
  // Each axis towards the points' heavier tail, so that the start, and the fit, turn with the
  // cloud rather than with the eigen solver's choice of sign.
  for (int axis = 0; axis < 2; ++axis) {
    double third_moment = 0.0;
    for (const Vector3& p : points) third_moment += std::pow(R.col(axis).dot(p), 3);
    if (third_moment < 0.0) R.col(axis) = -R.col(axis);
  }
  R.col(2) = R.col(0).cross(R.col(1));
  Superquadric sq;
  sq.T_cloud_sq.linear() = R;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> reach;
    reach.reserve(points.size());
    for (const Vector3& p : points) reach.push_back(std::abs(R.col(axis).dot(p)));
    std::nth_element(reach.begin(), reach.begin() + static_cast<std::ptrdiff_t>(reach.size() / 2),
                     reach.end());
    sq.size_m[axis] = std::max(reach[reach.size() / 2], 1e-3);
  }
  return sq;
}

/// One EMS run over a fixed set of points from one start.
struct EmsRun {
  Superquadric shape;
  double sigma2 = 1.0;
  int em_iterations = 0, switches = 0;
};

struct Ems {
  const std::vector<Vector3>& points;
  const SuperquadricFitOptions& options;
  double outlier_volume;
  Bounds bounds;
  /// How many of the S-step's similar shapes are refined, most promising first.
  std::size_t switch_candidates = 2;

  std::vector<double> weightsFor(const Superquadric& sq, double sigma2) const {
    return inlierProbabilities(distancesTo(sq, points), sigma2, options.outlier_ratio, outlier_volume);
  }

  /// The points' log-likelihood under the shape: how the runs from different starts compare.
  double logLikelihood(const EmsRun& run) const {
    const double w = std::clamp(options.outlier_ratio, 1e-6, 1.0 - 1e-6);
    const double peak = std::pow(2.0 * std::numbers::pi * run.sigma2, -1.5);
    double sum = 0.0;
    for (double d : distancesTo(run.shape, points)) {
      sum += std::log((1.0 - w) * peak * std::exp(-d * d / (2.0 * run.sigma2)) + w / outlier_volume);
    }
    return sum;
  }

  EmsRun run(const Superquadric& start, double sigma2, int max_iterations, bool with_switches) const {
    EmsRun state{start, sigma2, 0, 0};
    double cost = 0.0;
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
      state.em_iterations = iteration + 1;
      const std::vector<double> weights = weightsFor(state.shape, state.sigma2);
      const Superquadric next = refine(state.shape, points, weights, bounds, options.solver_iterations);
      const double next_cost = weightedCost(distancesTo(next, points), weights);
      const double weight_sum = std::max(std::accumulate(weights.begin(), weights.end(), 0.0), 1e-12);
      const double next_sigma2 = std::max(next_cost / (3.0 * weight_sum), 1e-12);
      const double relative_gain = (cost - next_cost) / std::max(next_cost, 1e-300);
      const bool settled = relative_gain < 0.1;
      const bool switches_done = !with_switches || state.switches >= options.max_switches;
      if ((next_cost < 1e-3 && iteration > 0) || (settled && switches_done && iteration > 4)) {
        state.shape = next;
        state.sigma2 = next_sigma2;
        break;
      }
      state.shape = next;
      state.sigma2 = next_sigma2;
      if (settled && iteration > 0 && !switches_done) {
        // The S-step: the similar shapes, best first, each refined; the first that beats the
        // fit so far replaces it.
        ++state.switches;
        std::vector<std::pair<double, Superquadric>> candidates;
        for (const Superquadric& candidate : similarShapes(next)) {
          const double c = weightedCost(distancesTo(candidate, points), weights);
          if (std::isfinite(c)) candidates.emplace_back(c, candidate);
        }
        std::sort(candidates.begin(), candidates.end(),
                  [](const auto& a, const auto& b) { return a.first < b.first; });
        const double to_beat = std::min(cost, next_cost);
        cost = next_cost;
        // A quick search refines the two most promising: the rest rarely win and cost as much each.
        if (candidates.size() > switch_candidates) candidates.resize(switch_candidates);
        for (const auto& candidate : candidates) {
          const Superquadric refined =
              refine(candidate.second, points, weights, bounds, options.solver_iterations);
          const double refined_cost = weightedCost(distancesTo(refined, points), weights);
          if (refined_cost < to_beat) {
            state.shape = refined;
            state.sigma2 = std::max(refined_cost / (3.0 * weight_sum), 1e-12);
            cost = refined_cost;
            break;
          }
        }
      } else {
        cost = next_cost;
      }
    }
    return state;
  }
};

/// Every `step`th point: a large cloud's shape is found on a few hundred of its points.
std::vector<Vector3> everyNth(const std::vector<Vector3>& points, std::size_t step) {
  std::vector<Vector3> kept;
  for (std::size_t i = 0; i < points.size(); i += step) kept.push_back(points[i]);
  return kept;
}

}  // namespace

void checkSuperquadricPoints(const std::vector<Vector3>& points) {
  if (points.size() < kMinSuperquadricPoints) {
    throwInvalidArgument(kWhere, "a superquadric needs at least " + std::to_string(kMinSuperquadricPoints) +
                                     " points, the cloud has " + std::to_string(points.size()) +
                                     ": touch more of the object");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throwInvalidArgument(kWhere, "point " + std::to_string(i + 1) + " of " + std::to_string(points.size()) +
                                       " has a coordinate that is not a finite number");
    }
  }
}

SuperquadricFit fitSuperquadric(const std::vector<Vector3>& points_in,
                                const SuperquadricFitOptions& options) {
  checkSuperquadricPoints(points_in);
  const NormalizedCloud cloud = normalize(points_in);
  const std::vector<Vector3>& points = cloud.points;
  const Superquadric axes = startFromAxes(points);

  // The outliers' room: the box around the points in their principal frame.
  Vector3 low = Vector3::Constant(1e300), high = Vector3::Constant(-1e300);
  double reach = 0.0;
  for (const Vector3& p : points) {
    const Vector3 local = axes.T_cloud_sq.linear().transpose() * p;
    low = low.cwiseMin(local);
    high = high.cwiseMax(local);
    reach = std::max(reach, p.cwiseAbs().maxCoeff());
  }
  const double outlier_volume = std::max((high - low).prod(), 1e-9);
  Bounds bounds{1e-3, 4.0 * reach, 4.0 * reach, std::nullopt, options.rests_on_support};
  if (options.support) {
    const Vector3 normal = options.support->normal.normalized();
    bounds.support = HalfSpace{
        normal, (options.support->offset / options.support->normal.norm() - normal.dot(cloud.centroid)) /
                    cloud.scale};
  }
  // EMS's start for the variance, in its frame where the farthest coordinate is 10.
  const double ems_scale = reach / 10.0;
  double sigma2 = std::cbrt(outlier_volume / std::pow(ems_scale, 3)) / 10.0 * ems_scale * ems_scale;

  // The starts: the previous fit, or the principal axes in each of their three orders (which
  // axis is the shape's z matters, since e1 and e2 shape it differently).
  const bool thorough = !options.start && options.search == SuperquadricSearch::kThorough;
  std::vector<Superquadric> starts;
  if (options.start) {
    Superquadric start = *options.start;
    start.size_m /= cloud.scale;
    start.T_cloud_sq.translation() = (start.T_cloud_sq.translation() - cloud.centroid) / cloud.scale;
    starts.push_back(start);
    // A start is trusted: the spread begins at what its own points say (the median squared
    // distance, as a Gaussian's), not at EMS's wide guess, which lets every point pull at first
    // and walks a refit away from where it was, towards a part that sticks out of it.
    std::vector<double> squared = distancesTo(start, points);
    for (double& d : squared) d *= d;
    std::nth_element(squared.begin(), squared.begin() + static_cast<std::ptrdiff_t>(squared.size() / 2),
                     squared.end());
    if (std::isfinite(squared[squared.size() / 2]))
      sigma2 = std::clamp(squared[squared.size() / 2] / (3.0 * 0.455), 1e-8, sigma2);
  } else {
    for (int by = 0; by < 3; ++by) starts.push_back(withAxesCycled(axes, by));
  }
  if (thorough) {
    // A partial view is a cap whose centre lies off the points along their thinnest axis, on
    // a side the points do not tell: half the middle spread either way.
    const auto spread = principalAxes(points);
    const Vector3 shift =
        0.5 * std::sqrt(std::max(spread.eigenvalues()[1], 0.0)) * spread.eigenvectors().col(0);
    for (int by = 0; by < 3; ++by) {
      for (const double side : {-1.0, 1.0}) {
        Superquadric shifted = withAxesCycled(axes, by);
        shifted.T_cloud_sq.translation() = side * shift;
        starts.push_back(shifted);
      }
    }
  }
  // The search runs on at most a few hundred points, the polish on all of them.
  constexpr std::size_t kSearchPoints = 400, kThoroughStartPoints = 250;
  const std::vector<Vector3> search_points =
      everyNth(points, (points.size() + kSearchPoints - 1) / kSearchPoints);
  const std::size_t switch_candidates = thorough ? 9 : 2;
  const Ems search{search_points, options, outlier_volume, bounds, switch_candidates};
  const std::vector<Vector3> start_points =
      thorough ? everyNth(points, (points.size() + kThoroughStartPoints - 1) / kThoroughStartPoints)
               : search_points;
  const Ems from_starts{start_points, options, outlier_volume, bounds, switch_candidates};
  // Each start gets a few EM steps (a thorough search: a whole run with its S-steps); the
  // likeliest goes on to the full run.
  std::optional<EmsRun> best;
  double best_likelihood = -std::numeric_limits<double>::infinity();
  for (const Superquadric& start : starts) {
    EmsRun run{start, sigma2, 0, 0};
    if (thorough)
      run = from_starts.run(start, sigma2, options.max_em_iterations, true);
    else if (starts.size() > 1)
      run = from_starts.run(start, sigma2, 3, false);
    const double likelihood = from_starts.logLikelihood(run);
    if (!best || likelihood > best_likelihood) {
      best = run;
      best_likelihood = likelihood;
    }
  }
  best = search.run(best->shape, best->sigma2, options.max_em_iterations, true);
  const Ems all{points, options, outlier_volume, bounds, switch_candidates};
  EmsRun final_run = *best;
  if (search_points.size() < points.size()) {
    const EmsRun polished = all.run(best->shape, best->sigma2, 3, false);
    final_run.shape = polished.shape;
    final_run.sigma2 = polished.sigma2;
  }

  SuperquadricFit fit;
  fit.em_iterations = final_run.em_iterations;
  fit.switches = final_run.switches;
  const std::vector<double> distances = distancesTo(final_run.shape, points);
  fit.inlier_probability =
      inlierProbabilities(distances, final_run.sigma2, options.outlier_ratio, outlier_volume);
  fit.sigma_m = std::sqrt(final_run.sigma2) * cloud.scale;
  fit.distances_m.reserve(distances.size());
  for (double d : distances) fit.distances_m.push_back(d * cloud.scale);
  fit.shape = final_run.shape;
  fit.shape.size_m *= cloud.scale;
  fit.shape.T_cloud_sq.translation() =
      cloud.centroid + cloud.scale * final_run.shape.T_cloud_sq.translation();
  return fit;
}

}  // namespace hx::shape
