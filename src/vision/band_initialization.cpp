// SPDX-License-Identifier: MIT
#include "vision/band_initialization.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hx::vision {

std::vector<StereoMarker> matchStereoMarkers(const StereoRig& rig, const std::vector<MarkerBlob>& left,
                                             const std::vector<MarkerBlob>& right,
                                             const InitializationOptions& options) {
  std::vector<StereoMarker> matched;
  for (const MarkerBlob& l : left) {
    const MarkerBlob* best = nullptr;
    double best_distance = std::numeric_limits<double>::infinity();
    for (const MarkerBlob& r : right) {
      if (r.colour != l.colour) continue;
      const double distance = rig.epipolarDistance(l.uv, r.uv);
      if (distance < best_distance) {
        best_distance = distance;
        best = &r;
      }
    }
    if (best == nullptr || best_distance > options.max_epipolar_distance_px) continue;
    const auto p = rig.triangulate(l.uv, best->uv);
    if (!p || p->z() < options.min_depth_m || p->z() > options.max_depth_m) continue;
    matched.push_back({l.colour, l.uv, best->uv, *p, best_distance});
  }
  return matched;
}

namespace {

// The centre of the ring through a and b, on the side of `third`, in the plane with normal n.
Vector3 centreFromChord(const Vector3& a, const Vector3& b, const Vector3& third, const Vector3& n,
                        double radius) {
  const Vector3 d = b - a;
  const Vector3 midpoint = 0.5 * (a + b);
  Vector3 v = d.cross(n).normalized();
  const double l = std::sqrt(std::max(0.0, radius * radius - d.squaredNorm() / 4.0));
  if (v.dot(third - midpoint) < 0.0) v = -v;
  return midpoint + l * v;
}

}  // namespace

InitializationResult initializeBandPose(const BandSpec& spec, const std::vector<StereoMarker>& markers,
                                        const InitializationOptions& options) {
  InitializationResult result;
  result.markers = markers;
  std::vector<const StereoMarker*> red, green;
  for (const StereoMarker& marker : markers)
    (marker.colour == MarkerColour::kGreen ? green : red).push_back(&marker);
  if (green.empty()) {
    result.failure = "no green marker seen in both images";
    return result;
  }
  if (red.size() < 3) {
    result.failure = "fewer than three red markers seen in both images";
    return result;
  }
  result.failure = "the ring centres from the two chords disagree";
  double best_disagreement = std::numeric_limits<double>::infinity();
  for (const StereoMarker* g : green) {
    const Vector3 p2 = g->p_left;
    std::vector<const StereoMarker*> by_distance = red;
    std::sort(by_distance.begin(), by_distance.end(), [&](const StereoMarker* a, const StereoMarker* b) {
      return (a->p_left - p2).squaredNorm() < (b->p_left - p2).squaredNorm();
    });
    const Vector3 p1 = by_distance[1]->p_left;
    const Vector3 p3 = by_distance[2]->p_left;
    const Vector3 d1 = p1 - p2;
    const Vector3 d2 = p3 - p2;
    Vector3 n = d1.cross(d2);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    const Vector3 m1 = centreFromChord(p2, p1, p3, n, spec.radius_m);
    const Vector3 m2 = centreFromChord(p2, p3, p1, n, spec.radius_m);
    const double disagreement = (m1 - m2).norm();
    if (disagreement > options.max_centre_disagreement_m || disagreement >= best_disagreement) continue;
    const Vector3 m = 0.5 * (m1 + m2);
    // The band axis runs from ring A (the green marker's) towards ring B: the other red
    // markers lie on the +x side of ring A's plane.
    Vector3 x = n;
    double side = 0.0;
    for (const StereoMarker* r : red) side += x.dot(r->p_left - m);
    if (side < 0.0) x = -x;
    Vector3 y = p2 - m;
    y = (y - y.dot(x) * x).normalized();
    const Vector3 z = x.cross(y);
    Matrix3 R;
    R << x, y, z;
    result.T_left_band = makeTransform(Quaternion(R), m);
    result.centre_disagreement_m = disagreement;
    result.success = true;
    result.failure.clear();
    best_disagreement = disagreement;
  }
  return result;
}

namespace {

// The rigid transform that best maps model points onto observed ones (Kabsch), T_obs_model.
Transform3 rigidFit(const std::vector<Vector3>& model, const std::vector<Vector3>& observed) {
  Vector3 model_mean = Vector3::Zero(), observed_mean = Vector3::Zero();
  for (std::size_t i = 0; i < model.size(); ++i) {
    model_mean += model[i];
    observed_mean += observed[i];
  }
  model_mean /= static_cast<double>(model.size());
  observed_mean /= static_cast<double>(model.size());
  Matrix3 covariance = Matrix3::Zero();
  for (std::size_t i = 0; i < model.size(); ++i)
    covariance += (observed[i] - observed_mean) * (model[i] - model_mean).transpose();
  const Eigen::JacobiSVD<Matrix3> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3 D = Matrix3::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Matrix3 R = svd.matrixU() * D * svd.matrixV().transpose();
  return makeTransform(Quaternion(R), observed_mean - R * model_mean);
}

}  // namespace

InitializationResult initializeBandPoseByModelFit(const BandSpec& spec,
                                                  const std::vector<StereoMarker>& markers,
                                                  double tolerance_m) {
  InitializationResult result;
  result.markers = markers;
  const std::vector<BandMarker> model = spec.markers();  // reds, then the green one last
  const Vector3 model_green = model.back().p_band;
  std::vector<const StereoMarker*> red, green;
  for (const StereoMarker& marker : markers)
    (marker.colour == MarkerColour::kGreen ? green : red).push_back(&marker);
  if (green.empty()) {
    result.failure = "no green marker seen in both images";
    return result;
  }
  if (red.size() < 2) {
    result.failure = "fewer than two red markers seen in both images";
    return result;
  }
  std::size_t best_inliers = 0;
  double best_error = std::numeric_limits<double>::infinity();
  for (const StereoMarker* g : green) {
    for (std::size_t a = 0; a < red.size(); ++a) {
      const double da = (red[a]->p_left - g->p_left).norm();
      for (std::size_t b = a + 1; b < red.size(); ++b) {
        const double db = (red[b]->p_left - g->p_left).norm();
        const double dab = (red[b]->p_left - red[a]->p_left).norm();
        for (std::size_t ka = 0; ka + 1 < model.size(); ++ka) {
          if (std::abs((model[ka].p_band - model_green).norm() - da) > tolerance_m) continue;
          for (std::size_t kb = 0; kb + 1 < model.size(); ++kb) {
            if (kb == ka || std::abs((model[kb].p_band - model_green).norm() - db) > tolerance_m ||
                std::abs((model[kb].p_band - model[ka].p_band).norm() - dab) > tolerance_m) {
              continue;
            }
            Transform3 T = rigidFit({model_green, model[ka].p_band, model[kb].p_band},
                                    {g->p_left, red[a]->p_left, red[b]->p_left});
            // Gather every red marker that this pose explains, and fit again to all of them.
            for (int round = 0; round < 2; ++round) {
              std::vector<Vector3> from{model_green}, to{g->p_left};
              for (const StereoMarker* r : red) {
                std::size_t nearest = 0;
                double nearest_distance = std::numeric_limits<double>::infinity();
                for (std::size_t k = 0; k + 1 < model.size(); ++k) {
                  const double distance = (T * model[k].p_band - r->p_left).norm();
                  if (distance < nearest_distance) {
                    nearest_distance = distance;
                    nearest = k;
                  }
                }
                if (nearest_distance <= tolerance_m) {
                  from.push_back(model[nearest].p_band);
                  to.push_back(r->p_left);
                }
              }
              if (from.size() < 3) break;
              T = rigidFit(from, to);
              if (round == 1) {
                double error = 0.0;
                for (std::size_t i = 0; i < from.size(); ++i) error += (T * from[i] - to[i]).squaredNorm();
                error = std::sqrt(error / static_cast<double>(from.size()));
                if (from.size() > best_inliers || (from.size() == best_inliers && error < best_error)) {
                  best_inliers = from.size();
                  best_error = error;
                  result.T_left_band = T;
                  result.success = true;
                }
              }
            }
          }
        }
      }
    }
  }
  if (!result.success) result.failure = "no red markers fit the band model around the green one";
  return result;
}

}  // namespace hx::vision
