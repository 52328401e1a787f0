// SPDX-License-Identifier: MIT
#include "shape/decomposition.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "shape/nearest_points.h"
#include "shape/superquadric_fit.h"
#include "shape/surface_metrics.h"

namespace hx::shape {
namespace {

/// At most this many points carry the search for a decomposition's splits; the parts found
/// are then settled on all of them.
constexpr std::size_t kSearchPoints = 300;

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

/// The mean distance from the points to their nearest part, each clipped at `clip_m`: a point
/// no part explains counts once, not by how far away it is.
double meanClippedDistance(const std::vector<Vector3>& points, const std::vector<Part>& parts,
                           double clip_m) {
  double sum = 0.0;
  for (const Vector3& p : points) {
    double nearest = clip_m;
    for (const Part& part : parts) nearest = std::min(nearest, std::abs(radialDistance(part.shape, p)));
    sum += nearest;
  }
  return sum / static_cast<double>(std::max<std::size_t>(points.size(), 1));
}

/// How far the parts and the cloud are from each other, both ways, each distance clipped at
/// `clip_m`: from each point to its nearest part, and from the parts' outer surface to the
/// nearest point beyond the cloud's own spacing. The second half keeps a part fitted to a small
/// patch from bulging where nothing was touched.
double clippedChamfer(const std::vector<Vector3>& points, const NearestPoints& cloud, double spacing_m,
                      const std::vector<Part>& parts, double clip_m) {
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
  const double from_points = meanClippedDistance(points, parts, clip_m);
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

/// How hard a part's fit tries: a search tries many cuts, most of them not kept, and judges
/// them against each other, so its fits stop early; the parts kept are fitted in full.
enum class Effort { kSearch, kFinal };

/// A superquadric for these points, or nothing when they cannot carry one: too few, flat, or
/// a fit thinner than `thinnest_m` somewhere (a sliver within the contacts' own scatter is no
/// solid part that was touched around).
std::optional<Superquadric> fitPart(const std::vector<Vector3>& points,
                                    const std::vector<std::size_t>& members,
                                    const DecompositionOptions& decomposition, Effort effort,
                                    double thinnest_m,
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
    if (effort == Effort::kSearch) {
      options.max_em_iterations = 8;
      options.max_switches = 1;
      options.solver_iterations = 2;
    }
    Superquadric shape = fitSuperquadric(pointsOf(points, members), options).shape;
    if (shape.size_m.minCoeff() < thinnest_m) return std::nullopt;
    return shape;
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // a cut that leaves a flat or tiny piece is not a split
  }
}

/// The parts with each point their member whose surface is nearest it.
std::vector<Part> assignNearest(const std::vector<Vector3>& points, const std::vector<Part>& parts) {
  std::vector<Part> assigned = parts;
  for (Part& part : assigned) part.members.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::size_t nearest = 0;
    for (std::size_t k = 1; k < parts.size(); ++k) {
      if (std::abs(radialDistance(parts[k].shape, points[i])) <
          std::abs(radialDistance(parts[nearest].shape, points[i]))) {
        nearest = k;
      }
    }
    assigned[nearest].members.push_back(i);
  }
  return assigned;
}

/// Each point to the part whose surface is nearest it, then each part refitted from where it
/// was; nothing when a part is left with too few points or a flat piece.
std::optional<std::vector<Part>> settle(const std::vector<Vector3>& points, const std::vector<Part>& parts,
                                        const DecompositionOptions& options, Effort effort,
                                        double thinnest_m) {
  std::vector<Part> settled = assignNearest(points, parts);
  for (Part& part : settled) {
    const auto shape = fitPart(points, part.members, options, effort, thinnest_m, part.shape);
    if (!shape) return std::nullopt;
    part.shape = *shape;
  }
  return settled;
}

/// The cloud's spacing: the median distance from a point to its nearest neighbour.
double cloudSpacing(const std::vector<Vector3>& points, const NearestPoints& cloud) {
  std::vector<double> neighbour_m;
  neighbour_m.reserve(points.size());
  for (const Vector3& p : points) neighbour_m.push_back(cloud.distance(p, 2));
  std::nth_element(neighbour_m.begin(),
                   neighbour_m.begin() + static_cast<std::ptrdiff_t>(neighbour_m.size() / 2),
                   neighbour_m.end());
  return neighbour_m[neighbour_m.size() / 2];
}

double rmsRadius(const std::vector<Vector3>& points) {
  Vector3 centroid = Vector3::Zero();
  for (const Vector3& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  double sum_squares = 0.0;
  for (const Vector3& p : points) sum_squares += (p - centroid).squaredNorm();
  return std::sqrt(sum_squares / static_cast<double>(points.size()));
}

/// Distances the decomposition judges by, against the cloud's own size, so that the scheme is
/// free of units: what counts as explained (and the thinnest a part may be: the contacts'
/// scatter, not a surface), and where a point's distance is clipped.
struct Scale {
  double explained_m, clip_m;
};
Scale scaleOf(double rms_radius_m) { return {0.03 * rms_radius_m, 0.1 * rms_radius_m}; }

/// Every k-th point, at most `most` of them: contacts come along strokes, so these spread
/// over all of them.
std::vector<Vector3> spreadSample(const std::vector<Vector3>& points, std::size_t most) {
  if (points.size() <= most) return points;
  std::vector<Vector3> sample;
  sample.reserve(most);
  for (std::size_t k = 0; k < most; ++k) sample.push_back(points[k * points.size() / most]);
  return sample;
}

/// A part's core and what sticks out of it (a mug's body and its handle). Each of its two
/// clusters' fits is grown over all the part's points expecting many outliers, so that what
/// sticks out stays outside it; the one that explains more points is the core, and the points
/// farther than `beyond_m` outside it, in one piece, are what sticks out. Nothing when there is
/// no such core.
/// The box around the points in their principal frame, as a superquadric between a box and
/// an ellipsoid: where a fit of a piece that sticks out starts. A handle's points seen from
/// outside look like part of a larger round thing, and a start at their centroid often finds
/// that; their box does not.
Superquadric envelopeOf(const std::vector<Vector3>& points, const std::vector<std::size_t>& members) {
  Vector3 centroid = Vector3::Zero();
  for (std::size_t i : members) centroid += points[i];
  centroid /= static_cast<double>(members.size());
  Matrix3 scatter = Matrix3::Zero();
  for (std::size_t i : members) scatter += (points[i] - centroid) * (points[i] - centroid).transpose();
  const Matrix3 axes = Eigen::SelfAdjointEigenSolver<Matrix3>(scatter).eigenvectors();
  Matrix3 R;
  R << axes.col(2), axes.col(1), axes.col(2).cross(axes.col(1));
  Vector3 low = Vector3::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (std::size_t i : members) {
    const Vector3 local = R.transpose() * (points[i] - centroid);
    low = low.cwiseMin(local);
    high = high.cwiseMax(local);
  }
  Superquadric envelope;
  envelope.T_cloud_sq.linear() = R;
  envelope.T_cloud_sq.translation() = centroid + R * (0.5 * (low + high));
  envelope.size_m = (0.5 * (high - low)).cwiseMax(1e-6 * (high - low).maxCoeff());
  return envelope;
}

struct CoreAndBeyond {
  std::vector<std::size_t> core, beyond;
  Superquadric core_shape;  ///< the grown fit, where the core's own fit starts
};

std::optional<CoreAndBeyond> coreAndBeyond(const std::vector<Vector3>& points, const Part& part,
                                           const std::array<std::optional<Superquadric>, 2>& clusters,
                                           const DecompositionOptions& options, double thinnest_m,
                                           double explained_m, double beyond_m, double link_m) {
  DecompositionOptions expecting_outliers = options;
  expecting_outliers.outlier_ratio = std::max(options.outlier_ratio, 0.4);
  std::optional<Superquadric> core;
  std::size_t most_explained = 0;
  for (const auto& cluster : clusters) {
    if (!cluster) continue;
    const auto grown =
        fitPart(points, part.members, expecting_outliers, Effort::kSearch, thinnest_m, *cluster);
    if (!grown) continue;
    std::size_t explained = 0;
    for (std::size_t i : part.members)
      explained += std::abs(radialDistance(*grown, points[i])) <= explained_m;
    if (explained > most_explained) {
      most_explained = explained;
      core = grown;
    }
  }
  if (!core) return std::nullopt;
  std::vector<std::size_t> within, outside;
  for (std::size_t i : part.members)
    (radialDistance(*core, points[i]) > beyond_m ? outside : within).push_back(i);
  // What sticks out is one piece: the largest set of the outside points linked by steps of at
  // most `link_m`. Stray points elsewhere stay with the core.
  std::vector<std::size_t> beyond;
  std::vector<bool> reached(outside.size(), false);
  for (std::size_t seed = 0; seed < outside.size(); ++seed) {
    if (reached[seed]) continue;
    std::vector<std::size_t> piece{seed};
    reached[seed] = true;
    for (std::size_t next = 0; next < piece.size(); ++next) {
      for (std::size_t k = 0; k < outside.size(); ++k) {
        if (!reached[k] && (points[outside[k]] - points[outside[piece[next]]]).norm() <= link_m) {
          reached[k] = true;
          piece.push_back(k);
        }
      }
    }
    if (piece.size() > beyond.size()) {
      beyond.clear();
      for (std::size_t k : piece) beyond.push_back(outside[k]);
    }
  }
  std::vector<bool> in_beyond(points.size(), false);
  for (std::size_t i : beyond) in_beyond[i] = true;
  for (std::size_t i : outside)
    if (!in_beyond[i]) within.push_back(i);
  return CoreAndBeyond{within, beyond, *core};
}

/// A part's points in two, each with its fit.
struct Cut {
  std::vector<std::size_t> first, second;
  Superquadric first_shape, second_shape;
};

/// The cuts of a part worth judging: its two clusters, the points its fit explains and the
/// rest, and its core and what sticks out of it; those whose pieces both carry a fit.
std::vector<Cut> cutsOf(const std::vector<Vector3>& points, const Part& part,
                        const DecompositionOptions& options, double thinnest_m, double explained_m,
                        double beyond_m, double link_m) {
  std::vector<Cut> cuts;
  if (part.members.size() < 2 * kMinSuperquadricPoints) return cuts;
  const auto add = [&](const std::vector<std::size_t>& first, const std::vector<std::size_t>& second,
                       const std::optional<Superquadric>& first_shape,
                       const std::optional<Superquadric>& second_shape) {
    if (first_shape && second_shape) cuts.push_back({first, second, *first_shape, *second_shape});
  };
  const auto [a, b] = twoClusters(points, part.members);
  const auto a_shape = fitPart(points, a, options, Effort::kSearch, thinnest_m),
             b_shape = fitPart(points, b, options, Effort::kSearch, thinnest_m);
  add(a, b, a_shape, b_shape);
  const auto [explained, not_explained] = explainedAndNot(points, part, explained_m);
  add(explained, not_explained, fitPart(points, explained, options, Effort::kSearch, thinnest_m),
      fitPart(points, not_explained, options, Effort::kSearch, thinnest_m));
  if (const auto core_and_beyond = coreAndBeyond(points, part, {a_shape, b_shape}, options, thinnest_m,
                                                 explained_m, beyond_m, link_m)) {
    const auto& [core, beyond, core_shape] = *core_and_beyond;
    add(core, beyond, fitPart(points, core, options, Effort::kSearch, thinnest_m, core_shape),
        fitPart(points, beyond, options, Effort::kSearch, thinnest_m, envelopeOf(points, beyond)));
  }
  return cuts;
}

/// The hierarchy of splits of a cloud, searched on a sample of it: each part is fitted to its
/// members among the sample, and each set of parts judged against the whole cloud, which a
/// sample's sparseness would flatter. It can stop at a few parts and go on later.
class SplitSearch {
 public:
  /// @throws std::invalid_argument as fitSuperquadric() does for the whole cloud.
  SplitSearch(const std::vector<Vector3>& cloud, const DecompositionOptions& options)
      : options_(options),
        judged_(cloud),
        sample_(spreadSample(cloud, kSearchPoints)),
        radius_(rmsRadius(cloud)),
        clip_m_(scaleOf(radius_).clip_m),
        explained_m_(scaleOf(radius_).explained_m),
        cloud_(cloud),
        spacing_m_(cloudSpacing(cloud, cloud_)),
        sample_spacing_m_(cloudSpacing(sample_, NearestPoints(sample_))) {
    SuperquadricFitOptions whole_options;
    whole_options.outlier_ratio = options.outlier_ratio;
    whole_options.search = SuperquadricSearch::kQuick;  // within the time a window's refit has
    whole_options.support = options.support;
    std::vector<std::size_t> all(sample_.size());
    for (std::size_t i = 0; i < sample_.size(); ++i) all[i] = i;
    parts_.push_back(Part{all, fitSuperquadric(sample_, whole_options).shape});
    cuts_of_.emplace_back();
    score_ = judge(parts_);
  }

  /// Splits while a split gains, up to `most` parts.
  void splitUpTo(int most) {
    while (static_cast<int>(parts_.size()) < most) {
      std::optional<std::vector<Part>> best;
      std::size_t best_part = 0;
      double best_score = score_;
      for (std::size_t j = 0; j < parts_.size(); ++j) {
        if (!cuts_of_[j]) {
          cuts_of_[j] = cutsOf(sample_, parts_[j], options_, thinnest(), explained_m_, clip_m_,
                               3.0 * sample_spacing_m_);
        }
        for (const Cut& cut : *cuts_of_[j]) {
          std::vector<Part> candidate = parts_;
          candidate[j] = Part{cut.first, cut.first_shape};
          candidate.push_back(Part{cut.second, cut.second_shape});
          const double candidate_score = judge(candidate);
          if (candidate_score < best_score) {
            best_score = candidate_score;
            best = std::move(candidate);
            best_part = j;
          }
        }
      }
      if (!best || !gains(best_score)) {
        if (best) rejected_ = std::move(*best);
        return;
      }
      parts_ = std::move(*best);
      score_ = best_score;
      cuts_of_[best_part].reset();  // a split leaves the other parts, and their cuts, as they were
      cuts_of_.emplace_back();
    }
  }

  /// Parts found elsewhere (on other points of the same object), settled on this search's
  /// sample; kept when they gain as a split would.
  void consider(const std::vector<Part>& parts) {
    if (parts.size() <= parts_.size()) return;
    auto settled = settle(sample_, parts, options_, Effort::kSearch, thinnest());
    if (!settled) return;
    // A part found among other points may have bent to them (a mug's body to its lining):
    // fitted afresh on its points here, it may be closer.
    for (Part& part : *settled) {
      const auto fresh = fitPart(sample_, part.members, options_, Effort::kSearch, thinnest());
      if (fresh && meanClippedDistance(*fresh, part.members) < meanClippedDistance(part.shape, part.members))
        part.shape = *fresh;
    }
    const double settled_score = judge(*settled);
    if (!gains(settled_score)) return;
    parts_ = *settled;
    score_ = settled_score;
    cuts_of_.assign(parts_.size(), std::nullopt);
  }

  /// The best split the search tried and did not keep, if any.
  const std::optional<std::vector<Part>>& rejected() const { return rejected_; }

  /// The parts as split, their members among the sample.
  const std::vector<Part>& parts() const { return parts_; }

  /// The parts, each sample point to the part nearest it and each part refitted from where it
  /// was (a cut's border settles where the shapes meet), while that helps.
  std::vector<Part> settled() const {
    std::vector<Part> parts = parts_;
    double score = score_;
    for (int round = 0; round < 2 && parts.size() > 1; ++round) {
      const auto settled = settle(sample_, parts, options_, Effort::kSearch, thinnest());
      if (!settled) break;
      const double settled_score = judge(*settled);
      if (settled_score >= score) break;
      parts = *settled;
      score = settled_score;
    }
    return parts;
  }

 private:
  // A part is no thinner than what counts as explained: the contacts' scatter, not a surface.
  double thinnest() const { return explained_m_; }
  // A gain must be a share of the score and more than a sliver of the cloud's size: a fit
  // already as close as the points' own spacing gains nothing real from a cut.
  bool gains(double candidate_score) const {
    return candidate_score <= (1.0 - options_.min_gain) * score_ &&
           score_ - candidate_score >= 0.003 * radius_;
  }
  double meanClippedDistance(const Superquadric& shape, const std::vector<std::size_t>& members) const {
    return shape::meanClippedDistance(pointsOf(sample_, members), {Part{{}, shape}}, clip_m_);
  }
  double judge(const std::vector<Part>& parts) const {
    return clippedChamfer(judged_, cloud_, spacing_m_, parts, clip_m_);
  }

  const DecompositionOptions& options_;
  const std::vector<Vector3>& judged_;
  std::vector<Vector3> sample_;
  double radius_, clip_m_, explained_m_;
  NearestPoints cloud_;
  double spacing_m_, sample_spacing_m_;
  std::vector<Part> parts_;
  std::vector<std::optional<std::vector<Cut>>> cuts_of_;  ///< each part's, fitted once
  double score_ = 0.0;
  std::optional<std::vector<Part>> rejected_;
};

/// The parts found on a sample of the points settled on all of them, and the previous parts
/// where they stand; nothing when a part keeps too few points to be fitted again.
std::optional<std::vector<Part>> finishParts(const std::vector<Vector3>& points,
                                             const std::vector<Part>& parts,
                                             const DecompositionOptions& options) {
  const auto [thinnest_m, clip_m] = scaleOf(rmsRadius(points));
  auto settled = settle(points, parts, options, Effort::kFinal, thinnest_m);
  if (!settled || options.previous.empty()) return settled;

  // The previous parts, carried over to the new points, stand unless the fresh ones are
  // markedly closer.
  const NearestPoints cloud(points);
  const double spacing_m = cloudSpacing(points, cloud);
  const double score = clippedChamfer(points, cloud, spacing_m, *settled, clip_m);
  std::vector<Part> previous;
  for (const Superquadric& shape : options.previous) previous.push_back(Part{{}, shape});
  if (auto carried = settle(points, previous, options, Effort::kFinal, thinnest_m)) {
    const double carried_score = clippedChamfer(points, cloud, spacing_m, *carried, clip_m);
    if (score > (1.0 - options.min_gain) * carried_score) return carried;
  }
  return settled;
}

/// How far the points scatter about their nearest part, robustly (the median distance, as a
/// Gaussian's standard deviation): the points lining a hollow, fewer than half, do not count.
double robustSpread(const std::vector<Vector3>& points, const std::vector<Part>& parts) {
  std::vector<double> distance_m;
  distance_m.reserve(points.size());
  for (const Vector3& p : points) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Part& part : parts) nearest = std::min(nearest, std::abs(radialDistance(part.shape, p)));
    distance_m.push_back(nearest);
  }
  std::nth_element(distance_m.begin(),
                   distance_m.begin() + static_cast<std::ptrdiff_t>(distance_m.size() / 2), distance_m.end());
  return 1.4826 * distance_m[distance_m.size() / 2];
}

/// Whether a point lies deeper than `depth_m` inside one of the parts.
bool deeperInside(const std::vector<Part>& parts, const Vector3& p, double depth_m) {
  return std::any_of(parts.begin(), parts.end(),
                     [&](const Part& part) { return radialDistance(part.shape, p) < -depth_m; });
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
    deep[i] = deeperInside(parts, points[i], depth_m);
    if (!deep[i]) others.push_back(points[i]);
  }
  std::vector<std::size_t> enclosed;
  if (others.empty()) return enclosed;
  const NearestPoints outer(others);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (deep[i] && outer.distance(points[i]) > 0.5 * depth_m) enclosed.push_back(i);
  return enclosed;
}

/// Whether the points lining a hollow stand apart from the rest, as across a wall: the points
/// near them (within a wall) that lie more than half a wall inside the solids are fewer than
/// four fifths of the lining. Points pressed into a solid's fit along a stroke (a banana's
/// underside below one straight part) deepen gradually from the rest, so about as many again
/// lie half-way down beside them; a mug's lining shows a fifth to a half as many.
bool standsApart(const std::vector<Vector3>& points, const std::vector<std::size_t>& lining,
                 const std::vector<Part>& solids, double wall_m) {
  std::vector<bool> is_lining(points.size(), false);
  for (std::size_t i : lining) is_lining[i] = true;
  const NearestPoints lining_points(pointsOf(points, lining));
  std::size_t half_way = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (is_lining[i] || lining_points.distance(points[i]) >= wall_m) continue;
    half_way += deeperInside(solids, points[i], 0.5 * wall_m);
  }
  return static_cast<double>(half_way) < 0.8 * static_cast<double>(lining.size());
}

/// A superquadric that the points lining a hollow line and that lies a wall's thickness within
/// the solids up to where those points reach (a hollow may open above them), or nothing. It is
/// fitted from each solid around most of the lining, shrunk by the wall, and only when none of
/// those fits holds, from the lining's own principal axes: a cup's inside follows its outside,
/// while a lining open at the top looks from its axes as much like a squat box across it, or a
/// spindle, as like the upright cylinder it is.
std::optional<Superquadric> liningFit(const std::vector<Vector3>& points,
                                      const std::vector<std::size_t>& members,
                                      const std::vector<Part>& solids, const DecompositionOptions& options,
                                      double explained_m, double wall_m, const Vector3& up,
                                      double highest_member) {
  std::vector<std::optional<Superquadric>> starts;
  for (const Part& solid : solids) {
    const auto around = std::count_if(members.begin(), members.end(), [&](std::size_t i) {
      return insideOutside(solid.shape, points[i]) < 1.0;
    });
    if (2 * static_cast<std::size_t>(around) < members.size()) continue;
    Superquadric shrunk = solid.shape;
    shrunk.size_m = (shrunk.size_m.array() - wall_m).max(0.5 * shrunk.size_m.array());
    starts.emplace_back(shrunk);
  }
  starts.emplace_back(std::nullopt);
  std::optional<Superquadric> best;
  std::size_t best_lining = 0;
  for (const auto& start : starts) {
    if (best && !start) break;  // a fit that follows a solid holds
    Superquadric cavity;
    try {
      SuperquadricFitOptions fit_options;
      fit_options.outlier_ratio = options.outlier_ratio;
      fit_options.search = SuperquadricSearch::kQuick;
      fit_options.start = start;
      cavity = fitSuperquadric(pointsOf(points, members), fit_options).shape;
    } catch (const std::invalid_argument&) {
      continue;
    }
    std::size_t lining = 0;
    for (std::size_t i : members) lining += std::abs(radialDistance(cavity, points[i])) <= 3.0 * explained_m;
    if (lining < members.size() / 2 || lining <= best_lining) continue;
    // Its lining lies a wall's thickness inside the solids, and so does its surface, but for
    // the rim, where the lining comes within a wall of the top (a quarter of it on mug seed 4).
    std::size_t below = 0, within = 0;
    for (const Vector3& facet_point : sampleSurface(surfaceMesh(cavity, 16), 400, 7)) {
      const Vector3 p = projectRadially(cavity, facet_point);
      if (up.dot(p) > highest_member) continue;
      ++below;
      within += deeperInside(solids, p, wall_m);
    }
    if (below == 0 || within < 0.75 * static_cast<double>(below)) continue;
    best = cavity;
    best_lining = lining;
  }
  return best;
}

/// The hollow a shape's enclosed points line (a mug's inside), or nothing when they line no
/// superquadric. A hollow whose points reach up to near the top of the solid around it opens
/// through that top: a finger reached in, so it is open there.
std::optional<Superquadric> fitCavity(const std::vector<Vector3>& points,
                                      const std::vector<std::size_t>& members,
                                      const std::vector<Part>& solids, const DecompositionOptions& options,
                                      double explained_m, double wall_m) {
  if (members.size() < kMinSuperquadricPoints) return std::nullopt;
  const Vector3 up = options.support ? options.support->normal : Vector3::UnitZ();
  double highest_member = -std::numeric_limits<double>::infinity();
  for (std::size_t i : members) highest_member = std::max(highest_member, up.dot(points[i]));
  const auto fitted = liningFit(points, members, solids, options, explained_m, wall_m, up, highest_member);
  if (!fitted) return std::nullopt;
  Superquadric cavity = *fitted;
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

/// Solids with a hollow taken out of them.
struct Hollowed {
  std::vector<Part> solids;
  Superquadric cavity;
};

/// The solids and the hollow, when points well inside the first parts found line one (a mug's
/// inner wall): the solids fitted again without those points, and the hollow to them.
std::optional<Hollowed> hollowOut(const std::vector<Vector3>& points, const std::vector<Part>& first,
                                  const std::optional<std::vector<Part>>& hint,
                                  const DecompositionOptions& options, double explained_m) {
  const std::vector<std::size_t> enclosed = enclosedPoints(points, first, 2.0 * explained_m);
  if (enclosed.size() < kMinSuperquadricPoints || enclosed.size() < points.size() / 20) return std::nullopt;
  std::vector<bool> is_enclosed(points.size(), false);
  for (std::size_t i : enclosed) is_enclosed[i] = true;
  std::vector<Vector3> outer;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!is_enclosed[i]) outer.push_back(points[i]);
  if (outer.size() < kMinSuperquadricPoints) return std::nullopt;
  // The outer points are decomposed afresh: the enclosed points may have asked for splits of
  // their own (a cup cut in two to hold its inner wall as well), or held back one that the
  // outer points make (a mug's body stretched over its handle and its lining, no split gaining
  // enough). The best split the first search did not keep is tried first. The previous solids
  // stand in only if they were fitted without a lining too.
  DecompositionOptions solid_options = options;
  if (!options.previous_hollow) solid_options.previous.clear();
  std::optional<std::vector<Part>> solids;
  try {
    SplitSearch search(outer, solid_options);
    if (hint) search.consider(*hint);
    search.splitUpTo(options.max_parts);
    // Fewer parts than the whole cloud's first search kept (a mug's body stretched over its
    // handle, the split short of its gain): those parts, fitted afresh on these points, are
    // tried too.
    if (search.parts().size() < first.size()) {
      search.consider(first);
      search.splitUpTo(options.max_parts);
    }
    solids = finishParts(outer, search.settled(), solid_options);
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // the outer points alone carry no solid
  }
  if (!solids) return std::nullopt;
  // The lining lies deeper inside the solids than the outer points scatter about them: a
  // finger whose bones are longer than the model's presses a whole stroke a few millimetres
  // in, and that is no hollow.
  const double wall_m = std::max(2.0 * explained_m, 2.0 * robustSpread(outer, *solids));
  const std::vector<std::size_t> lining = enclosedPoints(points, *solids, wall_m);
  if (lining.size() < points.size() / 20 || !standsApart(points, lining, *solids, wall_m))
    return std::nullopt;
  const auto cavity = fitCavity(points, lining, *solids, options, explained_m, wall_m);
  if (!cavity) return std::nullopt;
  return Hollowed{std::move(*solids), *cavity};
}

}  // namespace

ShapeFit decompose(const std::vector<Vector3>& points, const DecompositionOptions& options) {
  checkSuperquadricPoints(points);  // the search sees a sample; bad input anywhere is refused
  SplitSearch search(points, options);
  const auto [explained_m, clip_m] = scaleOf(rmsRadius(points));
  // A hollow shows among the first two parts (a mug's body and handle). Without one the
  // search goes on.
  search.splitUpTo(std::min(2, options.max_parts));
  const std::optional<Hollowed> hollowed =
      hollowOut(points, search.parts(), search.rejected(), options, explained_m);
  std::vector<Part> parts;
  if (hollowed) {
    parts = hollowed->solids;
  } else {
    search.splitUpTo(options.max_parts);
    const std::vector<Part> found = search.settled();
    parts = finishParts(points, found, options).value_or(assignNearest(points, found));
  }

  ShapeFit fit;
  fit.kind = ShapeKind::kSuperquadrics;
  for (const Part& part : parts) fit.primitives.push_back(Primitive::of(part.shape));
  if (hollowed) {
    fit.primitives.push_back(Primitive::of(hollowed->cavity));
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
