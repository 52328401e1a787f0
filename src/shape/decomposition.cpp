// SPDX-License-Identifier: MIT
#include "shape/decomposition.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "shape/superquadric_fit.h"

namespace hx::shape {
namespace {

struct Part {
  std::vector<std::size_t> members;
  Superquadric shape;
};

std::vector<Vector3> pointsOf(const std::vector<Vector3>& points, const std::vector<std::size_t>& members) {
  std::vector<Vector3> selected;
  selected.reserve(members.size());
  for (std::size_t i : members) selected.push_back(points[i]);
  return selected;
}

/// How far the parts are from the cloud: each point's distance to its nearest part, clipped at
/// `clip_m` so that a point no part explains counts once, not by how far away it is.
double clippedMeanDistance(const std::vector<Vector3>& points, const std::vector<Part>& parts,
                           double clip_m) {
  double sum = 0.0;
  for (const Vector3& p : points) {
    double nearest = clip_m;
    for (const Part& part : parts) nearest = std::min(nearest, std::abs(radialDistance(part.shape, p)));
    sum += nearest;
  }
  return sum / static_cast<double>(points.size());
}

/// Two clusters of a part's points (k-means from the two ends of their longest axis).
std::pair<std::vector<std::size_t>, std::vector<std::size_t>> twoClusters(
    const std::vector<Vector3>& points, const std::vector<std::size_t>& members) {
  Vector3 centroid = Vector3::Zero();
  for (std::size_t i : members) centroid += points[i];
  centroid /= static_cast<double>(members.size());
  Matrix3 scatter = Matrix3::Zero();
  for (std::size_t i : members) scatter += (points[i] - centroid) * (points[i] - centroid).transpose();
  const Vector3 axis = Eigen::SelfAdjointEigenSolver<Matrix3>(scatter).eigenvectors().col(2);
  const auto [lowest, highest] = std::minmax_element(
      members.begin(), members.end(),
      [&](std::size_t a, std::size_t b) { return axis.dot(points[a]) < axis.dot(points[b]); });
  Vector3 centre_a = points[*lowest], centre_b = points[*highest];
  std::vector<std::size_t> a, b;
  for (int iteration = 0; iteration < 20; ++iteration) {
    a.clear();
    b.clear();
    for (std::size_t i : members)
      ((points[i] - centre_a).squaredNorm() <= (points[i] - centre_b).squaredNorm() ? a : b).push_back(i);
    if (a.empty() || b.empty()) break;
    Vector3 next_a = Vector3::Zero(), next_b = Vector3::Zero();
    for (std::size_t i : a) next_a += points[i];
    for (std::size_t i : b) next_b += points[i];
    next_a /= static_cast<double>(a.size());
    next_b /= static_cast<double>(b.size());
    const bool moved = (next_a - centre_a).norm() + (next_b - centre_b).norm() > 0.0;
    centre_a = next_a;
    centre_b = next_b;
    if (!moved) break;
  }
  return {a, b};
}

/// The points a part's own fit explains and those it leaves out.
std::pair<std::vector<std::size_t>, std::vector<std::size_t>> explainedAndNot(
    const std::vector<Vector3>& points, const Part& part, double tolerance_m) {
  std::vector<std::size_t> explained, not_explained;
  for (std::size_t i : part.members) {
    (std::abs(radialDistance(part.shape, points[i])) <= tolerance_m ? explained : not_explained).push_back(i);
  }
  return {explained, not_explained};
}

/// A superquadric for these points, or nothing when they cannot carry one (too few, flat).
std::optional<Superquadric> fitPart(const std::vector<Vector3>& points,
                                    const std::vector<std::size_t>& members, double outlier_ratio) {
  if (members.size() < kMinSuperquadricPoints) return std::nullopt;
  try {
    SuperquadricFitOptions options;
    options.outlier_ratio = outlier_ratio;
    return fitSuperquadric(pointsOf(points, members), options).shape;
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // a cut that leaves a flat or tiny piece is not a split
  }
}

double rmsRadius(const std::vector<Vector3>& points) {
  Vector3 centroid = Vector3::Zero();
  for (const Vector3& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  double sum_squares = 0.0;
  for (const Vector3& p : points) sum_squares += (p - centroid).squaredNorm();
  return std::sqrt(sum_squares / static_cast<double>(points.size()));
}

}  // namespace

ShapeFit decompose(const std::vector<Vector3>& points, const DecompositionOptions& options) {
  SuperquadricFitOptions whole_options;
  whole_options.outlier_ratio = options.outlier_ratio;
  std::vector<std::size_t> all(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) all[i] = i;
  std::vector<Part> parts{{all, fitSuperquadric(points, whole_options).shape}};  // throws for bad input

  // Distances are judged against the cloud's own size, so the scheme is free of units.
  const double radius = rmsRadius(points);
  const double clip_m = 0.1 * radius, explained_m = 0.03 * radius;
  double score = clippedMeanDistance(points, parts, clip_m);
  while (static_cast<int>(parts.size()) < options.max_parts) {
    std::optional<std::vector<Part>> best;
    double best_score = score;
    for (std::size_t j = 0; j < parts.size(); ++j) {
      if (parts[j].members.size() < 2 * kMinSuperquadricPoints) continue;
      for (const auto& [first, second] :
           {twoClusters(points, parts[j].members), explainedAndNot(points, parts[j], explained_m)}) {
        const auto first_shape = fitPart(points, first, options.outlier_ratio);
        const auto second_shape = fitPart(points, second, options.outlier_ratio);
        if (!first_shape || !second_shape) continue;
        std::vector<Part> candidate = parts;
        candidate[j] = Part{first, *first_shape};
        candidate.push_back(Part{second, *second_shape});
        const double candidate_score = clippedMeanDistance(points, candidate, clip_m);
        if (candidate_score < best_score) {
          best_score = candidate_score;
          best = std::move(candidate);
        }
      }
    }
    if (!best || best_score > (1.0 - options.min_gain) * score) break;
    parts = std::move(*best);
    score = best_score;
  }

  ShapeFit fit;
  fit.kind = ShapeKind::kSuperquadrics;
  for (const Part& part : parts) fit.primitives.push_back(Primitive::of(part.shape));
  std::vector<bool> inlier;
  for (const Vector3& p : points) {
    double nearest = std::numeric_limits<double>::infinity();
    int nearest_part = -1;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const double d = std::abs(radialDistance(parts[k].shape, p));
      if (d < nearest) {
        nearest = d;
        nearest_part = static_cast<int>(k);
      }
    }
    fit.residuals_m.push_back(nearest);
    fit.parts.push_back(nearest_part);
    inlier.push_back(nearest <= clip_m);
  }
  fit.summarize(&inlier);
  return fit;
}

}  // namespace hx::shape
