// SPDX-License-Identifier: MIT
/// @file Calibration by touch: fingertip contacts with known geometry (the dots of a calibration
/// sheet, the table around it) calibrate the glove, the band offset and the bones at once.
///
/// A touch is a prompt ("dot 7, ring finger") and the samples the session registered while
/// that finger pressed: each sample's raw glove reading and the tracked band pose. The fingertip
/// the pipeline would compute from them is
/// `T_world_band * T_band_wrist * T_wrist_tip(bone scales, theta(raw))`, and the solver moves
/// the parameters so that it lands on the target. Robust nonlinear least squares (Ceres) over:
///
/// - the glove: every gain and coupling the held-pose calibration uses, and every offset;
/// - the band-to-wrist transform (a small turn and shift of the assumed one);
/// - a length scale per bone (each frame's offset from its parent, as people differ);
///
/// with priors that pull towards the start (the model and the held-pose result), sized by how
/// much people and held poses differ (docs/calibration-by-touch.md). Parameters no touch
/// reaches keep their start value: a finger that was never touched is not calibrated.
#pragma once

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/clock.h"
#include "core/transform.h"
#include "glove/calibration.h"
#include "hand/hand_model.h"

namespace hx::calibration {

/// Where a touch was meant to land, in the world.
struct TouchTarget {
  enum class Kind { kPoint, kPlane };
  Kind kind = Kind::kPoint;
  Vector3 p_world = Vector3::Zero();   ///< the dot, or any point of the plane
  Vector3 n_world = Vector3::UnitZ();  ///< kPlane: its unit normal
  int dot = -1;                        ///< the sheet's dot number; -1 for a free touch
};

/// One sample of a pressed fingertip: what the pipeline had when the session registered it.
struct TouchSample {
  Timestamp time;
  Eigen::VectorXd raw;  ///< the glove's raw reading, profile sensor order
  Transform3 T_world_band = Transform3::Identity();
};

/// One prompted touch: which finger, where, and the samples registered while it pressed.
struct Touch {
  hand::Finger finger = hand::Finger::kIndex;
  TouchTarget target;
  std::vector<TouchSample> samples;
};

/// "dot 7, ring finger" or "the table, thumb".
std::string describeTouch(const Touch& touch);
/// "thumb", "ring finger": a finger as the operator is told it.
std::string fingerInWords(hand::Finger finger);

struct TouchCalibrationOptions {
  /// How closely a person puts a fingertip on a dot (and the tracker's share), sd per axis.
  double touch_sd_mm = 1.5;
  /// A residual beyond this many sd counts less (Huber): a slipped finger does not rule.
  double robust_scale_sd = 2.5;
  /// Priors: how far a person's bones, band and glove are from the start.
  double bone_scale_sd = 0.06;
  double band_offset_sd_mm = 8.0;
  double band_offset_sd_deg = 6.0;
  double glove_offset_sd_deg = 6.0;
  /// A gain or coupling of the start calibration may be off by this much over its sensor's range.
  double glove_gain_sd_deg = 8.0;
  /// How fast the band may creep under the touches, in some direction; 0: it holds still (a
  /// robot's mount). The band offset is where it sat at the last touch, where the session starts.
  double band_slip_mm_per_min = 1.0;
  /// At most this many samples of each touch, evenly spread; each touch counts once.
  int samples_per_touch = 5;
  /// Held-out residual by k-fold cross-validation over the touches; 0 or 1: none.
  int folds = 5;
  /// A calibration whose held-out residual is above this is refused.
  double max_heldout_residual_mm = 6.0;
  /// A touch this far from its target after the calibration (ten touch sd) is not a touch of
  /// that finger on that target (the finger slipped, another dot or finger was touched): it is
  /// left out and named, and the calibration is solved again without it.
  double gross_outlier_mm = 15.0;
  /// More touches than this share left out means the touches disagree: refused.
  double max_left_out_fraction = 0.05;
  /// A finger touched in poses whose flexion spans less than this is named as poorly observed.
  double min_flexion_span_deg = 25.0;
  /// Fewer touches than this are refused.
  int min_touches = 6;
};

/// How well the calibration fits one touch: the distance from the target of the fingertip the
/// calibration computes, averaged over the touch's samples, before and after.
struct TouchResidual {
  std::string touch;  ///< describeTouch()
  hand::Finger finger = hand::Finger::kIndex;
  double before_mm = 0.0;
  double after_mm = 0.0;
  double heldout_mm = std::numeric_limits<double>::quiet_NaN();  ///< with this touch's fold left out
  /// A gross outlier, left out of the calibration (TouchCalibrationOptions::gross_outlier_mm);
  /// after_mm says how far off it was, and it has no held-out residual.
  bool left_out = false;
};

/// A parameter's estimate and its standard deviation (Ceres' covariance), when observed.
struct Uncertainty {
  std::string parameter;  ///< "band x", "band rotation z", "index_pip bone", ...
  double sd = 0.0;        ///< in mm, degrees or percent, as the name's unit says
  std::string unit;
};

/// The result: what the pipeline needs for this person and this strapping of the band.
struct HandCalibration {
  glove::GloveCalibration glove;
  Transform3 T_band_wrist = Transform3::Identity();  ///< where the band sat at the last touch
  /// Per frame of the model, the factor its offset from its parent is scaled by (1: unchanged).
  std::vector<double> bone_scales;
  std::vector<TouchResidual> residuals;  ///< per touch, in the input's order
  /// RMS over the touches the calibration used (none left out), after, before (with the start
  /// calibration) and held out (k-fold).
  double residual_mm = 0.0;
  double residual_before_mm = 0.0;
  double heldout_residual_mm = std::numeric_limits<double>::quiet_NaN();
  std::vector<Uncertainty> uncertainties;
  /// What the touches left poorly observed, named for the person, with what to touch.
  std::vector<std::string> unobserved;
  std::vector<hand::Finger> calibrated_fingers;
  int touches = 0;
  int iterations = 0;
  /// Where it came from, written to and read from the hand calibration file; the solver
  /// leaves it to the caller.
  struct Provenance {
    std::string date_utc;        ///< ISO 8601
    std::string source;          ///< "simulation: grid (seed 1)", "live: glove ..., cameras ..."
    std::string touches_hash;    ///< FNV-1a 64 of the touches, hex (hashTouches())
    double hand_length_m = 0.0;  ///< the hand model the bone scales apply to
    double hand_breadth_m = 0.0;
  } provenance;

  /// The joint covariance of the solver's parameters, to carry what the calibration leaves
  /// uncertain to any contact (fingertipCovariance()). Parameters no touch reached have their
  /// prior's variance; empty when Ceres could not compute it.
  struct ParameterCovariance {
    std::vector<int> bone_frames;   ///< the frames whose length scale is a parameter, in order
    std::vector<int> glove_joints;  ///< the joints with a glove block (offset, then a gain per sensor)
    /// Over the band's turn and shift (6, rad and m, turning the band-to-wrist transform from
    /// the left), then each bone's scale change, then each glove block, in the orders above.
    Eigen::MatrixXd matrix;
    /// The band's creep under the touches (3, m/s): its covariance with the parameters above
    /// (matrix.rows() x 3) and its own; empty when the band was held still. Not in the file: a
    /// session closed by touches carries them back from the last touch to its contacts.
    Eigen::MatrixXd creep_cross;
    Matrix3 creep = Matrix3::Zero();
  } parameter_covariance;
  /// How the band crept under the touches, in its frame (T_band_wrist is where it sat at the
  /// last touch): a band that creeps fast is better strapped tighter.
  Vector3 band_creep_mm_per_min = Vector3::Zero();
  /// How fast the band was taken to creep, in some direction (TouchCalibrationOptions::
  /// band_slip_mm_per_min): a session on this calibration grows each contact's covariance by
  /// it over the session's time, since the band keeps creeping after the last touch.
  double band_slip_mm_per_min = 1.0;

  /// The hand model with this person's bones.
  hand::HandModel scaledModel(const hand::HandModel& model) const;
  /// The touches left out as gross outliers, described ("dot 7, thumb"), in the input's order.
  std::vector<std::string> leftOut() const;
};

/// What the operator is told of a calibration made: "calibrated by touch: 60 touches, residual
/// 2.10 mm (before 21.40 mm), held out 2.61 mm", and the touches left out ("; left out, far
/// from its target: dot 7, thumb (133.2 mm)").
std::string describeCalibration(const HandCalibration& calibration);

/// Calibrates from `touches`, starting from `glove_start` and `T_band_wrist_start`.
/// @throws std::invalid_argument naming the touch and what to do: fewer than min_touches, a
///   touch with no samples (no contact), samples of the wrong size or with no finite reading,
///   a degenerate set (one finger in one pose), a held-out residual above the threshold, or
///   more gross outliers than max_left_out_fraction allows.
HandCalibration calibrateByTouch(const hand::HandModel& model, const glove::GloveCalibration& glove_start,
                                 const Transform3& T_band_wrist_start, const std::vector<Touch>& touches,
                                 const TouchCalibrationOptions& options = {});

/// The fingertip of `finger` in the world for one sample, as a calibration computes it; `model`
/// has the calibration's bones (HandCalibration::scaledModel()). Joints the finger does not
/// depend on may be NaN.
Vector3 fingertipInWorld(const hand::HandModel& model, const glove::GloveCalibration& glove,
                         const Transform3& T_band_wrist, hand::Finger finger, const TouchSample& sample);

/// What the calibration's own uncertainty makes of the fingertip of `finger` for one sample:
/// its covariance in the world (m^2), the parameters' covariance carried through the
/// kinematics' Jacobian. `scaled_model` is HandCalibration::scaledModel(). Zero when the
/// calibration has no parameter covariance.
Matrix3 fingertipCovariance(const HandCalibration& calibration, const hand::HandModel& scaled_model,
                            hand::Finger finger, const TouchSample& sample, double before_last_touch_s = 0.0);

/// FNV-1a 64-bit hash of the touches (targets and samples), as hex: identifies the data a
/// calibration came from.
std::string hashTouches(const std::vector<Touch>& touches);

/// The distance of a point from a touch's target, in metres (unsigned for a plane).
double distanceFromTarget(const TouchTarget& target, const Vector3& p_world);

}  // namespace hx::calibration
