// SPDX-License-Identifier: MIT
/// @file Glove calibration: from raw sensor readings to the hand model's joint angles.
///
/// Two methods, measured side by side (docs/glove.md):
///
/// - **paper**: the paper's linear map `theta = C * x + B` with one gain and one offset per
///   sensed joint, from two recorded poses whose model angles are known: the flat hand and the
///   fist for every joint they move. For joints they leave alike (abduction, the wrist, the
///   thumb's abduction) the same two-point rule uses the recorded pose that moves the joint
///   most, paired with the flat hand. This is how we calibrate the thumb, which the paper
///   leaves out.
/// - **best**: least squares over every sample of every recorded pose, where a joint's angle
///   may also depend on the sensors that real gloves couple into it (abduction sensors read
///   the flexion of the neighbouring fingers, Kahlesz et al. 2004). It is regularised towards
///   the paper's solution, with the weight chosen by leave-one-pose-out cross-validation
///   among candidates that include the paper's solution itself, so it is never worse than
///   the paper on poses it was not fitted to.
///
/// Either way, joints that follow another joint or are fixed take that from the profile.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

#include "core/method.h"
#include "glove/glove_profile.h"
#include "hand/hand_model.h"
#include "io/yaml_file.h"

namespace hx::glove {

/// The raw samples recorded while the operator held one named pose of the hand model.
struct PoseRecording {
  std::string pose;
  std::vector<Eigen::VectorXd> raw;
};

struct CalibrationOptions {
  Method method = Method::kBest;
  /// Two poses calibrate a joint only when its model angles differ by at least this much.
  double min_pose_difference_deg = 10.0;
  /// A sensor whose mean readings in the two poses differ by less is degenerate.
  double min_sensor_span_raw = 2.0;
  /// Candidate regularisation weights for `best` (scaled by the sample count); the paper's
  /// solution is always a candidate too.
  std::vector<double> ridge_weights{0.0, 1e-4, 1e-3, 1e-2, 1e-1, 1.0};
};

/// How well a calibration predicts the joints on poses not used to fit them.
struct JointResidual {
  std::string joint;
  double heldout_rms_deg = 0.0;  ///< NaN when no held-out pose exists for this joint
  int heldout_poses = 0;
};

class GloveCalibration {
 public:
  GloveCalibration(const GloveProfile& profile, Method method, Eigen::MatrixXd gain_rad_per_raw,
                   Eigen::VectorXd offset_rad);

  /// Joint angles (radians, model order) for one raw sample (profile sensor order). Invalid
  /// (NaN) readings give NaN for the joints they drive, never a number.
  /// @throws std::invalid_argument when raw has the wrong size.
  hand::JointVector jointAngles(const Eigen::VectorXd& raw) const;

  Method method() const { return method_; }
  const GloveProfile& profile() const { return *profile_; }
  /// C: rows are joints, columns sensors; zero for joints not driven by a sensor.
  const Eigen::MatrixXd& gain() const { return gain_; }
  const Eigen::VectorXd& offset() const { return offset_; }

  /// Provenance, written to and read from the calibration file.
  std::string date_utc;       ///< ISO 8601
  std::string raw_data_hash;  ///< FNV-1a 64 of the recorded samples, hex
  std::vector<std::string> poses;
  std::vector<JointResidual> residuals;

 private:
  const GloveProfile* profile_;
  Method method_;
  Eigen::MatrixXd gain_;
  Eigen::VectorXd offset_;
};

/// Fits a calibration from pose recordings; the result carries its quality report.
/// @throws std::invalid_argument when a recording names no pose of the model, has samples of
///   the wrong size or none, a joint has no two poses that differ in it (naming the pose to
///   record), or a sensor reads the same in the two poses that calibrate it.
GloveCalibration calibrateGlove(const GloveProfile& profile, const hand::HandModel& model,
                                const std::vector<PoseRecording>& recordings,
                                const CalibrationOptions& options = {});

/// Writes a calibration as one YAML map, the calibration file's content: for files that hold
/// a glove calibration among other things (calibration::HandCalibration).
void emitCalibration(YAML::Emitter& out, const GloveCalibration& calibration);
/// Reads a calibration from the map emitCalibration() writes. @throws hx::FileError as below.
GloveCalibration parseCalibration(const io::YamlNode& root, const GloveProfile& profile);

/// Writes a human-readable YAML calibration file (atomically).
void writeCalibration(const GloveCalibration& calibration, const std::filesystem::path& file);
/// Reads a calibration for `profile`. @throws hx::FileError naming file and line: a wrong
/// profile, an unknown joint or sensor, a non-finite gain.
GloveCalibration readCalibration(const std::filesystem::path& file, const GloveProfile& profile);

/// Whether the operator held a pose still while it was recorded.
struct HoldCheck {
  bool still = true;
  std::string sensor;      ///< the sensor that varied most
  double sd_raw = 0.0;     ///< its standard deviation over the recording
  double limit_raw = 0.0;  ///< the most it may vary
};
/// A pose was held still when no sensor's readings vary (sd) by more than `max_sd_fraction`
/// of its raw range; tremor stays well below, a hand that moves or drifts does not. NaN
/// readings are left out.
HoldCheck checkHold(const PoseRecording& recording, const GloveProfile& profile,
                    double max_sd_fraction = 0.015);

/// FNV-1a 64-bit hash of the samples, as hex: identifies the raw data a calibration came from.
std::string hashRecordings(const std::vector<PoseRecording>& recordings);

}  // namespace hx::glove
