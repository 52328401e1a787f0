// SPDX-License-Identifier: MIT
/// @file The wristband tracker: the paper's particle filter, and our better mode, behind one
/// frame-by-frame interface that always says what it knows.
///
/// Every frame gets a status: `initialized` (the pose was found from scratch in this frame),
/// `tracking` (followed from the previous frames) or `lost` (no pose: the band is not
/// visible, or what is visible does not verify). A lost band never yields a pose, and the
/// tracker re-initializes by itself as soon as the band can be found again.
///
/// **paper** follows the paper (PAPER-NOTES section 4): initialization from the green marker
/// and two red ones; then a particle filter over the 6D pose with 100 particles drawn from a
/// Gaussian of variance 0.45 around a constant-velocity prediction; each particle projects
/// the twelve red markers into both images (visible when the angle between the camera's
/// principal axis and the marker normal allows it) and is weighted `exp(lambda * m / f)`,
/// where f counts the red pixels inside yellow and m those the projected markers cover; the
/// estimate is the weighted mean with a quaternion average for the rotation. The paper gives
/// the variance without units: here translation is in millimetres and rotation in degrees, so
/// the spread is 0.67 mm and 0.67 degrees per axis (TrackerOptions). The paper's own results
/// decide that reading: read in centimetres and tenths of a radian, the filter scatters the
/// fingertip by 22 mm about the plane where the paper reports 5.4 (docs/vision.md).
///
/// **best** predicts the same way but then works only in a region around the prediction: it
/// segments that region, associates every predicted marker (red and green) with the nearest
/// blob of its colour, and refines the pose by robust Gauss-Newton on the reprojection
/// error in both images. Its weight, in effect, penalises model markers on non-red pixels,
/// which the paper's does not. When the prediction fails it initializes by fitting the band
/// model to the green marker and any two red ones (initializeBandPoseByModelFit()), which
/// unlike the paper's rule does not need both ring-A neighbours of the green marker, and
/// verifies that by the same refinement.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/method.h"
#include "core/transform.h"
#include "vision/band_initialization.h"
#include "vision/band_spec.h"
#include "vision/markers.h"
#include "vision/segmentation.h"
#include "vision/stereo_frame.h"
#include "vision/stereo_rig.h"

namespace hx::vision {

enum class TrackingStatus { kInitialized, kTracking, kLost };
const char* statusName(TrackingStatus status);

struct TrackerOptions {
  Method method = Method::kBest;
  std::uint64_t seed = 1;
  double velocity_damping = 1.0;  ///< of the constant-velocity motion model
  // The paper's particle filter.
  int particles = 100;
  double spread_variance = 0.45;
  double translation_unit_m = 0.001;                ///< the unit of the paper's variance for translation
  double rotation_unit_rad = 0.017453292519943295;  ///< and for rotation (a degree)
  double lambda = 300.0;                /// the paper leaves it open; chosen by experiment (docs/vision.md)
  double max_visible_angle_deg = 75.0;  ///< between the principal axis and a marker's normal
  double min_coverage = 0.2;            ///< m / f of the estimate below this: lost
  int min_red_pixels = 30;
  // Our mode.
  double association_gate_px = 14.0;
  int min_associations = 5;
  double max_rms_px = 1.0;
  /// What a marker's centre is believed to be off by in an image before its residuals say
  /// (sd per axis): blob centres of a blurred, partly covered marker (docs/vision.md). With
  /// labelled centres a fixed 0.25 px; with soft centres this many px per grey level of the
  /// noise measured around the band in each frame, and at least the minimum: soft centres take
  /// most of the noise out of each marker, but not what all markers share.
  double pose_noise_prior_px = 0.25;
  double pose_noise_prior_per_grey_sd = 0.04;
  double min_pose_noise_prior_px = 0.03;
  /// A tracked pose that associates fewer of its visible markers competes with a fresh
  /// initialization.
  double min_tracking_quality = 0.75;
  /// A fresh initialization this far from the prediction of a band tracked into the last
  /// frame is taken only with this many markers.
  double max_jump_deg = 15.0;
  double max_jump_m = 0.03;
  int min_unexpected_markers = 10;
  /// A fresh fit must explain the green marker: through red ones alone it may be turned by a
  /// marker's step about the band's axis (60 degrees). Unless the band was seen within the
  /// last `refit_without_green_s` and the fit turns it by at most `max_turn_without_green_deg`
  /// from there: then its last pose tells the steps apart, as the green marker would. A band
  /// lost for at most `refit_without_green_s` is first looked for from where it was last seen.
  bool fresh_fit_needs_green = true;
  double refit_without_green_s = 1.0;
  double max_turn_without_green_deg = 20.0;
  int roi_margin_px = 40;
  /// Marker centres from each pixel's share of marker colour (refineBlobCentres()), not from
  /// the labelled pixels alone. Sessions recorded before it replay without it.
  bool soft_blob_centres = true;
  double max_refine_view_angle_deg = 70.0;  ///< markers seen more obliquely are not used
  InitializationOptions initialization;
  BlobOptions blobs;
};

/// `options` with marker centres from their labelled pixels, as the tracker ran before soft
/// centres: a fixed noise prior, no jump check, no green marker asked of a fresh fit, and no
/// search where the band was last seen. Sessions
/// recorded then replay with it.
TrackerOptions withLabelledCentres(TrackerOptions options);

struct TrackResult {
  Timestamp time;
  TrackingStatus status = TrackingStatus::kLost;
  std::optional<Transform3> T_left_band;  ///< only when not lost
  /// 0..1: paper, the covered fraction m / f; best, the fraction of the visible markers
  /// that were associated and fit within the residual bound.
  double quality = 0.0;
  int markers_used = 0;
  double rms_px = 0.0;  ///< best: reprojection RMS of the markers used
  /// best: the pose's covariance from the refinement's Gauss-Newton information, scaled by the
  /// pixel noise the residuals show: of a small twist (rotation vector in rad, then translation
  /// in m) in the band's frame, T_true = T_left_band * exp(twist).
  std::optional<Matrix6> covariance;
  std::string why_lost;
};

/// How far the true pose lies from a result's pose, measured by the result's covariance: the
/// squared Mahalanobis distance of the twist from T_left_band to T_left_band_true (about 6 on
/// average when the covariance is exact; its 95 % ellipsoid is 12.592). NaN when the result
/// has no pose or no covariance.
double poseErrorMahalanobisSq(const TrackResult& result, const Transform3& T_left_band_true);

class BandTracker {
 public:
  BandTracker(const BandSpec& spec, const StereoRig& rig, TrackerOptions options = {});
  /// Tracks one stereo pair. Never throws for what is in the images.
  /// @throws std::invalid_argument when the images are not 8-bit BGR of the calibration's size.
  TrackResult track(const StereoFrame& frame);
  /// Forgets the motion history: the next frame initializes.
  void reset();
  /// Segments with `colours` from the next frame on (the room's light learned, colour_learning.h).
  void setColours(const BandColours& colours);
  const BandColours& colours() const { return spec_.colours; }
  /// The part of each image the last track() read: a recording that keeps these pixels
  /// gives the same result when tracked again in the same state.
  const FrameRegions& lastRead() const { return read_; }

 private:
  struct Association {
    int marker;  // index into markers_
    bool right;  // which image
    Vector2 uv;
  };
  std::optional<Transform3> predict() const;
  TrackResult trackPaper(const StereoFrame& frame);
  TrackResult trackBest(const StereoFrame& frame);
  /// The paper's initialization (paper) or the model fit (best).
  std::optional<Transform3> initialize(const cv::Mat& left_labels, const cv::Mat& right_labels,
                                       std::string& why) const;
  std::vector<Association> associate(const Transform3& T_left_band, const std::vector<MarkerBlob>& left,
                                     const std::vector<MarkerBlob>& right, int& visible) const;
  struct Refined {
    Transform3 T_left_band;
    double rms_px = 0.0;
    Matrix6 covariance = Matrix6::Zero();
  };
  /// `prior_sd_px`: the pixel noise a fit of few markers is assumed to have at least.
  Refined refine(const Transform3& T_left_band, const std::vector<Association>& associations,
                 double prior_sd_px) const;
  cv::Rect regionAround(const Transform3& T_left_band, bool right) const;
  /// Segments `region` of one image (all of it when empty) and notes that it was read.
  void segment(const StereoFrame& frame, bool right, const cv::Rect& region = {});
  void remember(const TrackResult& result);
  /// Whether the band was seen at most `seconds` before `now`.
  bool seenWithin(Timestamp now, double seconds) const;

  BandSpec spec_;
  StereoRig rig_;
  TrackerOptions options_;
  Segmenter segmenter_;
  std::vector<BandMarker> markers_;  // red then green
  std::mt19937_64 rng_;
  std::optional<Transform3> previous_, before_previous_;
  /// The band's last pose and when, kept while it is lost (previous_ is not).
  struct Seen {
    Transform3 T_left_band;
    Timestamp time;
  };
  std::optional<Seen> last_seen_;
  cv::Mat left_labels_, right_labels_;
  FrameRegions read_;
};

}  // namespace hx::vision
