// SPDX-License-Identifier: MIT
#include "vision/band_tracker.h"

#include <Eigen/Cholesky>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/units.h"

namespace hx::vision {

namespace {

// The pose moved by a small twist in the band frame: rotation vector w, translation v.
Transform3 perturb(const Transform3& T, const Vector6& delta) {
  Transform3 step = Transform3::Identity();
  const Vector3 w = delta.head<3>();
  if (w.norm() > 1e-12) step.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  step.translation() = delta.tail<3>();
  return T * step;
}

// Red pixels that belong to accepted marker blobs, with row prefix sums for counting the
// pixels inside a projected marker quickly: sums(y, x) = number in row y left of x.
struct RedCoverage {
  cv::Mat1i sums;
  long long total = 0;

  void build(const cv::Mat& labels, const std::vector<MarkerBlob>& blobs) {
    sums.create(labels.rows, labels.cols + 1);
    sums.setTo(0);
    cv::Mat1b red(labels.size(), std::uint8_t{0});
    for (const MarkerBlob& blob : blobs) {
      if (blob.colour != MarkerColour::kRed) continue;
      for (int y = blob.box.y; y < blob.box.y + blob.box.height; ++y) {
        const std::uint8_t* label = labels.ptr<std::uint8_t>(y);
        for (int x = blob.box.x; x < blob.box.x + blob.box.width; ++x) {
          if (label[x] & kRedBit) red(y, x) = 1;
        }
      }
    }
    total = 0;
    for (int y = 0; y < labels.rows; ++y) {
      int running = 0;
      int* row = sums[y];
      row[0] = 0;
      for (int x = 0; x < labels.cols; ++x) {
        running += red(y, x);
        row[x + 1] = running;
      }
      total += running;
    }
  }

  // Red pixels inside the convex quad with corners in order.
  int countInside(const std::array<Vector2, 4>& quad) const {
    double y_min = quad[0].y(), y_max = quad[0].y();
    for (const Vector2& corner : quad) {
      y_min = std::min(y_min, corner.y());
      y_max = std::max(y_max, corner.y());
    }
    const int first = std::max(0, static_cast<int>(std::ceil(y_min)));
    const int last = std::min(sums.rows - 1, static_cast<int>(std::floor(y_max)));
    int count = 0;
    for (int y = first; y <= last; ++y) {
      double x_min = 1e9, x_max = -1e9;
      for (int e = 0; e < 4; ++e) {
        const Vector2& a = quad[e];
        const Vector2& b = quad[(e + 1) % 4];
        // Horizontal edges add nothing their neighbours' end points do not.
        if (a.y() == b.y() || y < std::min(a.y(), b.y()) || y > std::max(a.y(), b.y())) continue;
        const double x = a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        x_min = std::min(x_min, x);
        x_max = std::max(x_max, x);
      }
      const int x0 = std::max(0, static_cast<int>(std::ceil(x_min)));
      const int x1 = std::min(sums.cols - 2, static_cast<int>(std::floor(x_max)));
      if (x1 >= x0) count += sums(y, x1 + 1) - sums(y, x0);
    }
    return count;
  }
};

// The sensor noise (sd, grey levels) of an image within `region`, from the median magnitude
// of its second differences (Immerkaer's mask, whose response to white noise has 6 sd): the
// median ignores the edges of band and markers, which are a minority of the pixels. The
// responses are whole numbers, so the median is read within its unit, as grouped data are.
double greyNoiseSd(const cv::Mat& bgr, const cv::Rect& region) {
  if (region.width < 8 || region.height < 8) return 0.0;  // and so n > 0 below
  cv::Mat grey, response;
  cv::cvtColor(bgr(region), grey, cv::COLOR_BGR2GRAY);
  const cv::Mat1f mask = (cv::Mat1f(3, 3) << 1, -2, 1, -2, 4, -2, 1, -2, 1);
  cv::filter2D(grey, response, CV_16S, mask, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
  std::vector<int> counts(16 * 255 + 1, 0);
  int n = 0;
  for (int y = 1; y < response.rows - 1; ++y) {
    const std::int16_t* row = response.ptr<std::int16_t>(y);
    for (int x = 1; x < response.cols - 1; ++x, ++n)
      ++counts[static_cast<std::size_t>(std::abs(static_cast<int>(row[x])))];
  }
  double below = 0.0;
  for (std::size_t m = 0; m < counts.size(); ++m) {
    if (below + counts[m] >= n / 2.0) {
      const double median = std::max(0.0, static_cast<double>(m) - 0.5 + (n / 2.0 - below) / counts[m]);
      return median / (6.0 * 0.6745);
    }
    below += counts[m];
  }
  return 0.0;
}

}  // namespace

const char* statusName(TrackingStatus status) {
  switch (status) {
    case TrackingStatus::kInitialized:
      return "initialized";
    case TrackingStatus::kTracking:
      return "tracking";
    case TrackingStatus::kLost:
      return "lost";
  }
  return "lost";
}

TrackerOptions withLabelledCentres(TrackerOptions options) {
  options.soft_blob_centres = false;
  options.max_jump_deg = 360.0;
  options.max_jump_m = 1e9;
  options.fresh_fit_needs_green = false;
  options.refit_without_green_s = 0.0;
  return options;
}

double poseErrorMahalanobisSq(const TrackResult& result, const Transform3& T_left_band_true) {
  if (!result.T_left_band || !result.covariance) return std::numeric_limits<double>::quiet_NaN();
  const Vector6 error = twistOf(result.T_left_band->inverse() * T_left_band_true);
  return error.dot(result.covariance->ldlt().solve(error));
}

BandTracker::BandTracker(const BandSpec& spec, const StereoRig& rig, TrackerOptions options)
    : spec_(spec),
      rig_(rig),
      options_(options),
      segmenter_(spec.colours),
      markers_(spec.markers()),
      rng_(options.seed) {}

void BandTracker::reset() {
  previous_.reset();
  before_previous_.reset();
  last_seen_.reset();
}

void BandTracker::setColours(const BandColours& colours) {
  spec_.colours = colours;
  segmenter_ = Segmenter(colours);
}

std::optional<Transform3> BandTracker::predict() const {
  if (!previous_) return std::nullopt;
  if (!before_previous_) return previous_;
  // Constant velocity: the last frame-to-frame motion once more, damped by
  // `velocity_damping` (1: plain constant velocity) so that an estimation error in one
  // frame is not extrapolated at full strength into the next.
  const Transform3 motion = *previous_ * before_previous_->inverse();
  return interpolate(*previous_, motion * *previous_, options_.velocity_damping);
}

bool BandTracker::seenWithin(Timestamp now, double seconds) const {
  return last_seen_ && toSeconds(now - last_seen_->time) <= seconds;
}

void BandTracker::remember(const TrackResult& result) {
  if (result.T_left_band) {
    before_previous_ = result.status == TrackingStatus::kInitialized ? std::nullopt : previous_;
    previous_ = result.T_left_band;
    last_seen_ = Seen{*result.T_left_band, result.time};
  } else {
    previous_.reset();
    before_previous_.reset();
  }
}

TrackResult BandTracker::track(const StereoFrame& frame) {
  for (const cv::Mat* image : {&frame.left, &frame.right}) {
    if (image->type() != CV_8UC3 || image->cols != rig_.left.width || image->rows != rig_.left.height) {
      throwInvalidArgument("hx::vision::BandTracker::track()",
                           expectedGot("8-bit BGR images of " + std::to_string(rig_.left.width) + " x " +
                                           std::to_string(rig_.left.height) + " (the calibration's size)",
                                       std::to_string(image->cols) + " x " + std::to_string(image->rows) +
                                           " with " + std::to_string(image->channels()) + " channels"));
    }
  }
  read_ = {};
  TrackResult result = options_.method == Method::kPaper ? trackPaper(frame) : trackBest(frame);
  result.time = frame.time;
  if (result.status == TrackingStatus::kLost) result.T_left_band.reset();
  remember(result);
  return result;
}

std::optional<Transform3> BandTracker::initialize(const cv::Mat& left_labels, const cv::Mat& right_labels,
                                                  std::string& why) const {
  const auto left = findMarkerBlobs(left_labels, options_.blobs);
  const auto right = findMarkerBlobs(right_labels, options_.blobs);
  const std::vector<StereoMarker> matched = matchStereoMarkers(rig_, left, right, options_.initialization);
  const InitializationResult init = options_.method == Method::kPaper
                                        ? initializeBandPose(spec_, matched, options_.initialization)
                                        : initializeBandPoseByModelFit(spec_, matched);
  if (!init.success) {
    why = init.failure;
    return std::nullopt;
  }
  return init.T_left_band;
}

void BandTracker::segment(const StereoFrame& frame, bool right, const cv::Rect& region) {
  const cv::Mat& image = right ? frame.right : frame.left;
  const cv::Rect whole(0, 0, image.cols, image.rows);
  const cv::Rect area = region.area() > 0 ? (region & whole) : whole;
  segmenter_.segment(image, right ? right_labels_ : left_labels_, area);
  cv::Rect& read = right ? read_.right : read_.left;
  read = read.area() > 0 ? (read | area) : area;
}

TrackResult BandTracker::trackPaper(const StereoFrame& frame) {
  TrackResult result;
  segment(frame, false);
  segment(frame, true);
  const std::optional<Transform3> prediction = predict();
  if (!prediction) {
    std::string why;
    if (const auto pose = initialize(left_labels_, right_labels_, why)) {
      result.status = TrackingStatus::kInitialized;
      result.T_left_band = pose;
      result.quality = 1.0;
    } else {
      result.why_lost = why;
    }
    return result;
  }

  const auto left_blobs = findMarkerBlobs(left_labels_, options_.blobs);
  const auto right_blobs = findMarkerBlobs(right_labels_, options_.blobs);
  RedCoverage coverage[2];
  coverage[0].build(left_labels_, left_blobs);
  coverage[1].build(right_labels_, right_blobs);
  const double f = static_cast<double>(coverage[0].total + coverage[1].total);
  if (f < options_.min_red_pixels) {
    result.why_lost = "too few red pixels inside yellow";
    return result;
  }

  const std::vector<BandMarker> red = spec_.redMarkers();
  const double cos_visible = std::cos(degToRad(options_.max_visible_angle_deg));
  const auto coverageOf = [&](const Transform3& T_left_band) {
    int m = 0;
    for (int image = 0; image < 2; ++image) {
      const Transform3 T_camera_band = image == 0 ? T_left_band : rig_.T_right_left * T_left_band;
      const Camera& camera = image == 0 ? rig_.left : rig_.right;
      for (const BandMarker& marker : red) {
        const Vector3 n = T_camera_band.linear() * marker.n_band;
        // Visible when the normal faces the camera along its principal axis (-z).
        if (-n.z() < cos_visible) continue;
        std::array<Vector2, 4> quad;
        bool inside = true;
        const std::array<Vector3, 4> corners = markerCorners(spec_, marker);
        for (int c = 0; c < 4 && inside; ++c) {
          const auto uv = camera.project(T_camera_band * corners[c]);
          if (!uv)
            inside = false;
          else
            quad[c] = *uv;
        }
        if (inside) m += coverage[image].countInside(quad);
      }
    }
    return m;
  };

  // Particles around the constant-velocity prediction.
  const double sd_t = std::sqrt(options_.spread_variance) * options_.translation_unit_m;
  const double sd_r = std::sqrt(options_.spread_variance) * options_.rotation_unit_rad;
  std::normal_distribution<double> normal;
  std::vector<Transform3> particles(static_cast<std::size_t>(options_.particles));
  std::vector<double> log_weights(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    Eigen::Matrix<double, 6, 1> delta;
    for (int k = 0; k < 3; ++k) delta[k] = sd_r * normal(rng_);
    for (int k = 3; k < 6; ++k) delta[k] = sd_t * normal(rng_);
    particles[i] = i == 0 ? *prediction : perturb(*prediction, delta);
    log_weights[i] = options_.lambda * coverageOf(particles[i]) / f;
  }
  const double top = *std::max_element(log_weights.begin(), log_weights.end());
  std::vector<double> weights(particles.size());
  std::vector<Quaternion> rotations(particles.size());
  Vector3 mean = Vector3::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    weights[i] = std::exp(log_weights[i] - top);
    total += weights[i];
    mean += weights[i] * particles[i].translation();
    rotations[i] = Quaternion(particles[i].linear());
  }
  const Transform3 estimate = makeTransform(averageRotation(rotations, weights), mean / total);
  const double quality = coverageOf(estimate) / f;
  result.quality = std::min(1.0, quality);
  if (quality < options_.min_coverage) {
    result.why_lost = "the model markers cover too few red pixels";
    return result;
  }
  result.status = TrackingStatus::kTracking;
  result.T_left_band = estimate;
  return result;
}

cv::Rect BandTracker::regionAround(const Transform3& T_left_band, bool right) const {
  const Transform3 T_camera_band = right ? rig_.T_right_left * T_left_band : T_left_band;
  const Camera& camera = right ? rig_.right : rig_.left;
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const BandMarker& marker : markers_) {
    const auto uv = camera.project(T_camera_band * marker.p_band);
    if (!uv) continue;
    x0 = std::min(x0, uv->x());
    y0 = std::min(y0, uv->y());
    x1 = std::max(x1, uv->x());
    y1 = std::max(y1, uv->y());
  }
  if (x1 < x0) return {};
  const int margin = options_.roi_margin_px;
  const cv::Rect box(static_cast<int>(x0) - margin, static_cast<int>(y0) - margin,
                     static_cast<int>(x1 - x0) + 2 * margin, static_cast<int>(y1 - y0) + 2 * margin);
  return box & cv::Rect(0, 0, camera.width, camera.height);
}

std::vector<BandTracker::Association> BandTracker::associate(const Transform3& T_left_band,
                                                             const std::vector<MarkerBlob>& left,
                                                             const std::vector<MarkerBlob>& right,
                                                             int& visible) const {
  std::vector<Association> associations;
  visible = 0;
  const double cos_max = std::cos(degToRad(options_.max_refine_view_angle_deg));
  struct Predicted {
    int marker;
    Vector2 uv;
    double area;
  };
  for (int image = 0; image < 2; ++image) {
    const Transform3 T_camera_band = image == 0 ? T_left_band : rig_.T_right_left * T_left_band;
    const Camera& camera = image == 0 ? rig_.left : rig_.right;
    const std::vector<MarkerBlob>& blobs = image == 0 ? left : right;
    std::vector<Predicted> predicted;
    for (int k = 0; k < static_cast<int>(markers_.size()); ++k) {
      const BandMarker& marker = markers_[static_cast<std::size_t>(k)];
      const Vector3 p = T_camera_band * marker.p_band;
      const Vector3 n = T_camera_band.linear() * marker.n_band;
      // Facing the camera along the viewing ray, not too obliquely.
      if (n.dot(-p.normalized()) < cos_max) continue;
      const auto uv = camera.project(p);
      if (!uv || !camera.contains(*uv)) continue;
      // Its expected area in pixels: a blob much smaller is partly hidden (its centroid is
      // off), one much larger has merged with a neighbour.
      predicted.push_back({k, *uv, projectedMarkerArea(camera, T_camera_band, spec_, marker)});
    }
    visible += static_cast<int>(predicted.size());
    std::vector<bool> taken(blobs.size(), false);
    for (const Predicted& prediction : predicted) {
      const MarkerColour colour = markers_[static_cast<std::size_t>(prediction.marker)].colour;
      // The gate stays below half the distance to the nearest other marker of this colour, so
      // a prediction that is off never takes a neighbour's blob.
      double gate = options_.association_gate_px;
      for (const Predicted& other : predicted) {
        if (other.marker != prediction.marker &&
            markers_[static_cast<std::size_t>(other.marker)].colour == colour) {
          gate = std::min(gate, 0.5 * (other.uv - prediction.uv).norm());
        }
      }
      int best = -1;
      double best_distance = gate;
      for (std::size_t b = 0; b < blobs.size(); ++b) {
        if (taken[b] || blobs[b].colour != colour) continue;
        if (blobs[b].area < 0.6 * prediction.area || blobs[b].area > 1.5 * prediction.area) continue;
        const double distance = (blobs[b].uv - prediction.uv).norm();
        if (distance < best_distance) {
          best_distance = distance;
          best = static_cast<int>(b);
        }
      }
      if (best >= 0) {
        taken[static_cast<std::size_t>(best)] = true;
        associations.push_back({prediction.marker, image == 1, blobs[static_cast<std::size_t>(best)].uv});
      }
    }
  }
  return associations;
}

BandTracker::Refined BandTracker::refine(const Transform3& T_start,
                                         const std::vector<Association>& associations,
                                         double prior_sd_px) const {
  Refined refined{T_start};
  Transform3& T = refined.T_left_band;
  const auto residuals = [&](const Transform3& T_left_band, Eigen::VectorXd& r) {
    r.resize(static_cast<Eigen::Index>(2 * associations.size()));
    for (std::size_t i = 0; i < associations.size(); ++i) {
      const Association& a = associations[i];
      const Transform3 T_camera_band = a.right ? rig_.T_right_left * T_left_band : T_left_band;
      const Camera& camera = a.right ? rig_.right : rig_.left;
      const auto uv = camera.project(T_camera_band * markers_[static_cast<std::size_t>(a.marker)].p_band);
      const Vector2 error = uv ? Vector2(*uv - a.uv) : Vector2(1e3, 1e3);
      r.segment<2>(static_cast<Eigen::Index>(2 * i)) = error;
    }
  };
  Eigen::VectorXd r, r_plus, r_minus, w;
  Matrix6 information = Matrix6::Zero();
  for (int iteration = 0; iteration < 8; ++iteration) {
    residuals(T, r);
    Eigen::MatrixXd J(r.size(), 6);
    for (int k = 0; k < 6; ++k) {
      Vector6 step = Vector6::Zero();
      step[k] = k < 3 ? 1e-5 : 1e-6;
      residuals(perturb(T, step), r_plus);
      residuals(perturb(T, -step), r_minus);
      J.col(k) = (r_plus - r_minus) / (2.0 * step[k]);
    }
    // Huber weights: a wrong association pulls with bounded force.
    w.resize(r.size());
    for (Eigen::Index i = 0; i < r.size(); i += 2) {
      const double e = r.segment<2>(i).norm();
      const double weight = e <= 2.0 ? 1.0 : 2.0 / e;
      w[i] = w[i + 1] = weight;
    }
    information = J.transpose() * w.asDiagonal() * J;
    Matrix6 H = information;
    H.diagonal().array() += 1e-6 * (H.diagonal().array() + 1.0);
    const Vector6 delta = -H.ldlt().solve(J.transpose() * w.asDiagonal() * r);
    T = perturb(T, delta);
    if (delta.head<3>().norm() < 1e-7 && delta.tail<3>().norm() < 1e-7) break;
  }
  residuals(T, r);
  const auto n = static_cast<double>(r.size());
  refined.rms_px = r.size() > 0 ? std::sqrt(r.squaredNorm() / (n / 2.0)) : 0.0;
  // The pixel noise: what the residuals show beyond the six they fit, pooled with a prior
  // of a few degrees of freedom so that a fit of few markers does not claim to be exact.
  const double prior_dof = 4.0;
  const double weighted_squares = w.size() == r.size() ? r.cwiseProduct(w).dot(r) : r.squaredNorm();
  const double noise_px2 =
      (weighted_squares + prior_dof * prior_sd_px * prior_sd_px) / std::max(1.0, n - 6.0 + prior_dof);
  Matrix6 H = information;
  H.diagonal().array() += 1e-9 * (H.diagonal().array() + 1.0);
  refined.covariance = noise_px2 * H.ldlt().solve(Matrix6::Identity());
  return refined;
}

TrackResult BandTracker::trackBest(const StereoFrame& frame) {
  TrackResult result;
  const auto attempt = [&](const Transform3& start, bool full_frame_labels) -> bool {
    std::vector<MarkerBlob> left, right;
    cv::Rect left_roi, right_roi;  // the whole images when empty
    if (full_frame_labels) {
      left = findMarkerBlobs(left_labels_, options_.blobs);
      right = findMarkerBlobs(right_labels_, options_.blobs);
    } else {
      left_roi = regionAround(start, false);
      right_roi = regionAround(start, true);
      segment(frame, false, left_roi.area() > 0 ? left_roi : cv::Rect(0, 0, 1, 1));
      segment(frame, true, right_roi.area() > 0 ? right_roi : cv::Rect(0, 0, 1, 1));
      left = findMarkerBlobs(left_labels_, options_.blobs, left_roi);
      right = findMarkerBlobs(right_labels_, options_.blobs, right_roi);
    }
    double prior_px = options_.pose_noise_prior_px;  // the pose noise prior for this frame's fits
    if (options_.soft_blob_centres) {
      refineBlobCentres(frame.left, left_labels_, left_roi, left);
      refineBlobCentres(frame.right, right_labels_, right_roi, right);
      // The noise around the band, read where the tracker read this frame anyway.
      const cv::Rect around_left = full_frame_labels ? regionAround(start, false) : left_roi;
      const cv::Rect around_right = full_frame_labels ? regionAround(start, true) : right_roi;
      const double noise =
          0.5 * (greyNoiseSd(frame.left, around_left) + greyNoiseSd(frame.right, around_right));
      prior_px = std::max(options_.min_pose_noise_prior_px, options_.pose_noise_prior_per_grey_sd * noise);
    }
    int visible = 0;
    Transform3 T = start;
    std::vector<Association> associations = associate(T, left, right, visible);
    Refined refined{T};
    for (int round = 0; round < 2 && static_cast<int>(associations.size()) >= options_.min_associations;
         ++round) {
      refined = refine(T, associations, prior_px);
      T = refined.T_left_band;
      associations = associate(T, left, right, visible);
    }
    if (static_cast<int>(associations.size()) < options_.min_associations) {
      result.why_lost = "too few markers associated";
      return false;
    }
    refined = refine(T, associations, prior_px);
    T = refined.T_left_band;
    // Drop associations that the refined pose does not explain, then fit once more.
    std::vector<Association> inliers;
    for (const Association& a : associations) {
      const Transform3 T_camera_band = a.right ? rig_.T_right_left * T : T;
      const Camera& camera = a.right ? rig_.right : rig_.left;
      const auto uv = camera.project(T_camera_band * markers_[static_cast<std::size_t>(a.marker)].p_band);
      if (uv && (*uv - a.uv).norm() <= options_.max_rms_px) inliers.push_back(a);
    }
    if (static_cast<int>(inliers.size()) < options_.min_associations) {
      result.why_lost = "too few markers fit the band model";
      return false;
    }
    if (inliers.size() < associations.size()) {
      associations = std::move(inliers);
      refined = refine(T, associations, prior_px);
      T = refined.T_left_band;
    }
    if (refined.rms_px > options_.max_rms_px) {
      result.why_lost = "the markers do not fit the band model";
      return false;
    }
    // The red markers repeat every 60 degrees about the band's axis: a fresh fit through red
    // ones alone may be turned by a marker's step. The green marker is the one that tells.
    const auto near_last_seen = [&] {
      return seenWithin(frame.time, options_.refit_without_green_s) &&
             radToDeg(rotationDistance(T, last_seen_->T_left_band)) <= options_.max_turn_without_green_deg;
    };
    if (full_frame_labels && options_.fresh_fit_needs_green &&
        std::none_of(associations.begin(), associations.end(),
                     [&](const Association& a) {
                       return markers_[static_cast<std::size_t>(a.marker)].colour == MarkerColour::kGreen;
                     }) &&
        !near_last_seen()) {
      result.why_lost = "the green marker does not fit where the band model puts it";
      return false;
    }
    result.T_left_band = T;
    result.why_lost.clear();
    result.markers_used = static_cast<int>(associations.size());
    result.rms_px = refined.rms_px;
    result.covariance = refined.covariance;
    result.quality = visible > 0 ? std::min(1.0, static_cast<double>(associations.size()) / visible) : 0.0;
    return true;
  };

  // First the constant-velocity prediction, then the last pose itself (the motion changed).
  // A fit that explains few of the markers it expects may have slipped: then a fresh
  // initialization competes with it below.
  // A band lost a moment ago is looked for where it was last seen, first: it cannot have
  // moved far, and its green marker may be turned away, which a fresh initialization needs.
  std::optional<TrackResult> tracked;
  const std::optional<Transform3> prediction = predict();
  const bool seen_a_moment_ago = !previous_ && seenWithin(frame.time, options_.refit_without_green_s);
  if ((prediction && attempt(*prediction, false)) ||
      (previous_ && before_previous_ && attempt(*previous_, false)) ||
      (seen_a_moment_ago && attempt(last_seen_->T_left_band, false))) {
    tracked = result;
  }
  if (tracked) {
    // Found again where it was last seen: its motion since is not known.
    tracked->status = seen_a_moment_ago ? TrackingStatus::kInitialized : TrackingStatus::kTracking;
    if (tracked->quality >= options_.min_tracking_quality) return *tracked;
  }
  segment(frame, false);
  segment(frame, true);
  std::string why;
  const auto initial = initialize(left_labels_, right_labels_, why);
  if (!initial) {
    if (tracked) return *tracked;
    result.why_lost = why;
    return result;
  }
  result = TrackResult();
  const bool found = attempt(*initial, true);
  if (tracked && (!found || tracked->markers_used >= result.markers_used)) return *tracked;
  if (!found) return result;
  // The band was followed into the last frame, and a fit far from where it should be now
  // is more likely one of the band's near symmetries, fit through few markers, than a jump no
  // hand makes in a frame. Then this frame is lost, and the next initializes afresh.
  if (prediction && result.markers_used < options_.min_unexpected_markers &&
      (radToDeg(rotationDistance(*result.T_left_band, *prediction)) > options_.max_jump_deg ||
       (result.T_left_band->translation() - prediction->translation()).norm() > options_.max_jump_m)) {
    if (tracked) return *tracked;
    TrackResult lost;
    lost.why_lost = "a fresh fit far from the band's last pose";
    return lost;
  }
  result.status = TrackingStatus::kInitialized;
  return result;
}

}  // namespace hx::vision
