// SPDX-License-Identifier: MIT
#include "shape/decomposition.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "shape/nearest_points.h"
#include "shape/superquadric_fit.h"
#include "shape/surface_metrics.h"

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

/// How far the parts and the cloud are from each other, both ways, each distance clipped at
/// `clip_m` (so a point no part explains counts once, not by how far away it is): from each
/// point to its nearest part, and from the parts' outer surface to the nearest point beyond
/// the cloud's own spacing. The second half keeps a part fitted to a small patch from bulging
/// where nothing was touched.
double clippedChamfer(const std::vector<Vector3>& points, const NearestPoints& cloud, double spacing_m,
                      const std::vector<Part>& parts, double clip_m) {
  double to_parts = 0.0;
  for (const Vector3& p : points) {
    double nearest = clip_m;
    for (const Part& part : parts) nearest = std::min(nearest, std::abs(radialDistance(part.shape, p)));
    to_parts += nearest;
  }
  double to_points = 0.0;
  std::size_t outer_samples = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    for (const Vector3& facet_point : sampleSurface(surfaceMesh(parts[k].shape, 16), 400, k + 1)) {
      const Vector3 s = projectRadially(parts[k].shape, facet_point);
      // A part's surface inside another part is not the object's surface.
      bool inside_another = false;
      for (std::size_t other = 0; other < parts.size() && !inside_another; ++other) {
        inside_another = other != k && insideOutside(parts[other].shape, s) < 1.0;
      }
      if (inside_another) continue;
      to_points += std::clamp(cloud.distance(s) - spacing_m, 0.0, clip_m);
      ++outer_samples;
    }
  }
  const double from_points = to_parts / static_cast<double>(points.size());
  return outer_samples > 0 ? 0.5 * (from_points + to_points / static_cast<double>(outer_samples))
                           : from_points;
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

/// A superquadric for these points, or nothing when they cannot carry one: too few, flat, or
/// a fit thinner than `thinnest_m` somewhere (a sliver within the contacts' own scatter is no
/// solid part that was touched around).
std::optional<Superquadric> fitPart(const std::vector<Vector3>& points,
                                    const std::vector<std::size_t>& members,
                                    const DecompositionOptions& decomposition, double thinnest_m,
                                    const std::optional<Superquadric>& start = std::nullopt) {
  if (members.size() < kMinSuperquadricPoints) return std::nullopt;
  try {
    SuperquadricFitOptions options;
    options.outlier_ratio = decomposition.outlier_ratio;
    options.search = SuperquadricSearch::kQuick;  // many parts are tried, most of them not kept
    options.support = decomposition.support;
    if (options.support) {
      // The part that holds the object's lowest point stands on the table; the others keep above it.
      const Vector3& up = options.support->normal;
      double lowest_member = std::numeric_limits<double>::infinity(), lowest = lowest_member;
      for (std::size_t i : members) lowest_member = std::min(lowest_member, up.dot(points[i]));
      for (const Vector3& p : points) lowest = std::min(lowest, up.dot(p));
      options.rests_on_support = lowest_member <= lowest;
    }
    options.start = start;
    Superquadric shape = fitSuperquadric(pointsOf(points, members), options).shape;
    if (shape.size_m.minCoeff() < thinnest_m) return std::nullopt;
    return shape;
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // a cut that leaves a flat or tiny piece is not a split
  }
}

/// Each point to the part whose surface is nearest it, then each part refitted from where it
/// was; nothing when a part is left with too few points or a flat piece.
std::optional<std::vector<Part>> settle(const std::vector<Vector3>& points, const std::vector<Part>& parts,
                                        const DecompositionOptions& options, double thinnest_m) {
  std::vector<Part> settled = parts;
  for (Part& part : settled) part.members.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::size_t nearest = 0;
    for (std::size_t k = 1; k < parts.size(); ++k) {
      if (std::abs(radialDistance(parts[k].shape, points[i])) <
          std::abs(radialDistance(parts[nearest].shape, points[i]))) {
        nearest = k;
      }
    }
    settled[nearest].members.push_back(i);
  }
  for (Part& part : settled) {
    const auto shape = fitPart(points, part.members, options, thinnest_m, part.shape);
    if (!shape) return std::nullopt;
    part.shape = *shape;
  }
  return settled;
}

double rmsRadius(const std::vector<Vector3>& points) {
  Vector3 centroid = Vector3::Zero();
  for (const Vector3& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  double sum_squares = 0.0;
  for (const Vector3& p : points) sum_squares += (p - centroid).squaredNorm();
  return std::sqrt(sum_squares / static_cast<double>(points.size()));
}

/// The solid parts of the points: the hierarchy of splits, settled, and the previous parts
/// where they stand.
std::vector<Part> solidParts(const std::vector<Vector3>& points, const DecompositionOptions& options) {
  SuperquadricFitOptions whole_options;
  whole_options.outlier_ratio = options.outlier_ratio;
  whole_options.search = SuperquadricSearch::kQuick;  // within the time a window's refit has
  whole_options.support = options.support;
  std::vector<std::size_t> all(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) all[i] = i;
  std::vector<Part> parts{{all, fitSuperquadric(points, whole_options).shape}};  // throws for bad input

  // Distances are judged against the cloud's own size, so the scheme is free of units.
  const double radius = rmsRadius(points);
  const double clip_m = 0.1 * radius, explained_m = 0.03 * radius;
  // A part is no thinner than what counts as explained: the contacts' scatter, not a surface.
  const double thinnest_m = explained_m;
  const NearestPoints cloud(points);
  // The cloud's spacing: the median distance from a point to its nearest neighbour.
  std::vector<double> neighbour_m;
  neighbour_m.reserve(points.size());
  for (const Vector3& p : points) neighbour_m.push_back(cloud.distance(p, 2));
  std::nth_element(neighbour_m.begin(),
                   neighbour_m.begin() + static_cast<std::ptrdiff_t>(neighbour_m.size() / 2),
                   neighbour_m.end());
  const double spacing_m = neighbour_m[neighbour_m.size() / 2];
  double score = clippedChamfer(points, cloud, spacing_m, parts, clip_m);
  while (static_cast<int>(parts.size()) < options.max_parts) {
    std::optional<std::vector<Part>> best;
    double best_score = score;
    for (std::size_t j = 0; j < parts.size(); ++j) {
      if (parts[j].members.size() < 2 * kMinSuperquadricPoints) continue;
      for (const auto& [first, second] :
           {twoClusters(points, parts[j].members), explainedAndNot(points, parts[j], explained_m)}) {
        const auto first_shape = fitPart(points, first, options, thinnest_m);
        const auto second_shape = fitPart(points, second, options, thinnest_m);
        if (!first_shape || !second_shape) continue;
        std::vector<Part> candidate = parts;
        candidate[j] = Part{first, *first_shape};
        candidate.push_back(Part{second, *second_shape});
        const double candidate_score = clippedChamfer(points, cloud, spacing_m, candidate, clip_m);
        if (candidate_score < best_score) {
          best_score = candidate_score;
          best = std::move(candidate);
        }
      }
    }
    // A gain must be a share of the score and more than a sliver of the cloud's size: a fit
    // already as close as the points' own spacing gains nothing real from a cut.
    if (!best || best_score > (1.0 - options.min_gain) * score || score - best_score < 0.003 * radius) break;
    parts = std::move(*best);
    score = best_score;
  }

  // Each point to the part nearest it, each part refitted from where it was: a cut's border
  // settles where the shapes meet. Kept while it helps.
  for (int round = 0; round < 2 && parts.size() > 1; ++round) {
    const auto settled = settle(points, parts, options, thinnest_m);
    if (!settled) break;
    const double settled_score = clippedChamfer(points, cloud, spacing_m, *settled, clip_m);
    if (settled_score >= score) break;
    parts = *settled;
    score = settled_score;
  }

  // The previous parts, carried over to the new points, stand unless the fresh ones are
  // markedly closer.
  if (!options.previous.empty()) {
    std::vector<Part> previous;
    for (const Superquadric& shape : options.previous) previous.push_back(Part{{}, shape});
    if (const auto carried = settle(points, previous, options, thinnest_m)) {
      const double carried_score = clippedChamfer(points, cloud, spacing_m, *carried, clip_m);
      if (score > (1.0 - options.min_gain) * carried_score) parts = *carried;
    }
  }

  return parts;
}

/// The points that line a hollow inside the solid parts: deeper than `depth_m` below a part's
/// surface, and farther than half that from every point that is not (a wall's thickness away
/// from the outer surface). A fit that bulges past its points encloses some, but they lie
/// among the others.
std::vector<std::size_t> enclosedPoints(const std::vector<Vector3>& points, const std::vector<Part>& parts,
                                        double depth_m) {
  std::vector<bool> deep(points.size(), false);
  std::vector<Vector3> others;
  for (std::size_t i = 0; i < points.size(); ++i) {
    deep[i] = std::any_of(parts.begin(), parts.end(),
                          [&](const Part& part) { return radialDistance(part.shape, points[i]) < -depth_m; });
    if (!deep[i]) others.push_back(points[i]);
  }
  std::vector<std::size_t> enclosed;
  if (others.empty()) return enclosed;
  const NearestPoints outer(others);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (deep[i] && outer.distance(points[i]) > 0.5 * depth_m) enclosed.push_back(i);
  return enclosed;
}

/// The hollow a shape's enclosed points line (a mug's inside), or nothing when they line no
/// superquadric. A hollow whose points reach up to near the top of the solid around it opens
/// through that top: a finger reached in, so it is open there.
std::optional<Superquadric> fitCavity(const std::vector<Vector3>& points,
                                      const std::vector<std::size_t>& members,
                                      const std::vector<Part>& solids, const DecompositionOptions& options,
                                      double explained_m) {
  if (members.size() < kMinSuperquadricPoints) return std::nullopt;
  Superquadric cavity;
  try {
    SuperquadricFitOptions fit_options;
    fit_options.outlier_ratio = options.outlier_ratio;
    fit_options.search = SuperquadricSearch::kQuick;
    cavity = fitSuperquadric(pointsOf(points, members), fit_options).shape;
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
  std::size_t lining = 0;
  for (std::size_t i : members) lining += std::abs(radialDistance(cavity, points[i])) <= 3.0 * explained_m;
  if (lining < members.size() / 2) return std::nullopt;
  const Vector3 up = options.support ? options.support->normal : Vector3::UnitZ();
  double highest_member = -std::numeric_limits<double>::infinity();
  for (std::size_t i : members) highest_member = std::max(highest_member, up.dot(points[i]));
  // A hollow lies within the solids, up to where its points reach (it may open above them).
  std::size_t below = 0, within = 0;
  for (const Vector3& facet_point : sampleSurface(surfaceMesh(cavity, 16), 400, 7)) {
    const Vector3 p = projectRadially(cavity, facet_point);
    if (up.dot(p) > highest_member) continue;
    ++below;
    within += std::any_of(solids.begin(), solids.end(),
                          [&](const Part& part) { return insideOutside(part.shape, p) < 1.0; });
  }
  if (below == 0 || within < 0.9 * static_cast<double>(below)) return std::nullopt;
  // The cavity's axis nearest the vertical, and how high it and its points reach.
  const Matrix3 R = cavity.T_cloud_sq.linear();
  int k = 0;
  for (int axis = 1; axis < 3; ++axis)
    k = std::abs(R.col(axis).dot(up)) > std::abs(R.col(k).dot(up)) ? axis : k;
  const Vector3 along = R.col(k).dot(up) >= 0.0 ? Vector3(R.col(k)) : Vector3(-R.col(k));
  const Vector3 centre = cavity.T_cloud_sq.translation();
  const double bottom = up.dot(centre - cavity.size_m[k] * along);
  double solid_top = -std::numeric_limits<double>::infinity();
  for (const Part& part : solids) {
    if (part.shape.size_m.minCoeff() <= 0.0) continue;
    for (const Vector3& v : surfaceMesh(part.shape, 16).vertices) solid_top = std::max(solid_top, up.dot(v));
  }
  const double height = highest_member - bottom;
  if (height <= 0.0 || solid_top - highest_member > 0.35 * height) return cavity;
  // Open through the top: the cavity's top raised above the solid's, its bottom kept.
  const double top = solid_top + 0.1 * height;
  const double half = 0.5 * (top - bottom) / std::max(along.dot(up), 1e-6);
  cavity.T_cloud_sq.translation() = centre + (half - cavity.size_m[k]) * along;
  cavity.size_m[k] = half;
  return cavity;
}

}  // namespace

ShapeFit decompose(const std::vector<Vector3>& points, const DecompositionOptions& options) {
  std::vector<Part> parts = solidParts(points, options);
  const double radius = rmsRadius(points);
  const double clip_m = 0.1 * radius, explained_m = 0.03 * radius;

  // Points well inside the solids line a hollow (a mug's inner wall): the solids are fitted
  // again without them, and the hollow to them, taken out of the solids.
  std::optional<Superquadric> cavity;
  std::vector<std::size_t> enclosed = enclosedPoints(points, parts, 2.0 * explained_m);
  if (enclosed.size() >= kMinSuperquadricPoints && enclosed.size() >= points.size() / 20) {
    std::vector<bool> is_enclosed(points.size(), false);
    for (std::size_t i : enclosed) is_enclosed[i] = true;
    std::vector<Vector3> outer;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!is_enclosed[i]) outer.push_back(points[i]);
    if (outer.size() >= kMinSuperquadricPoints) {
      try {
        // One solid is refitted from where it was; several are decomposed afresh, since the
        // enclosed points may have asked for their splits.
        std::optional<std::vector<Part>> settled;
        if (parts.size() == 1) settled = settle(outer, parts, options, 0.03 * rmsRadius(outer));
        std::vector<Part> solids = settled ? *settled : solidParts(outer, options);
        const std::vector<std::size_t> lining = enclosedPoints(points, solids, 2.0 * explained_m);
        cavity = fitCavity(points, lining, solids, options, explained_m);
        if (cavity) parts = std::move(solids);
      } catch (const std::invalid_argument&) {
        // The outer points alone carry no solid: the first fit stands.
      }
    }
  }

  ShapeFit fit;
  fit.kind = ShapeKind::kSuperquadrics;
  for (const Part& part : parts) fit.primitives.push_back(Primitive::of(part.shape));
  if (cavity) {
    fit.primitives.push_back(Primitive::of(*cavity));
    fit.primitives.back().cavity = true;
  }
  std::vector<bool> inlier;
  for (const Vector3& p : points) {
    double nearest = std::numeric_limits<double>::infinity();
    int nearest_part = -1;
    for (std::size_t k = 0; k < fit.primitives.size(); ++k) {
      const double d = fit.primitives[k].distance(p);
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
