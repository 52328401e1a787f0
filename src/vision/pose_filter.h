// SPDX-License-Identifier: MIT
/// @file The band's pose smoothed over time: a constant-velocity Kalman filter.
///
/// A tracked pose's error is close to white from frame to frame (in a warm, dim room, the
/// rotation errors of successive frames correlate by -0.1), while the band itself moves
/// smoothly: so a filter that weighs each measured pose by its covariance against the motion
/// so far takes much of the error out without lagging a steady motion. The state is the pose
/// and its twist velocity, both in the band's frame; the process noise is white acceleration.
#pragma once

#include <optional>

#include "core/clock.h"
#include "core/transform.h"

namespace hx::vision {

struct PoseFilterOptions {
  /// The white acceleration of the band: sd of its angular (rad/s^2) and linear (m/s^2)
  /// acceleration over one second. Larger follows faster changes of motion and smooths less.
  double angular_acceleration_sd = 2.0;
  double linear_acceleration_sd = 0.3;
  /// After a gap this long (the band was lost) the filter starts afresh from the next pose.
  double max_gap_s = 0.25;
  /// A measured pose this far from the prediction (squared Mahalanobis distance over the six
  /// dimensions) is a change the motion model cannot explain: the filter starts afresh.
  double max_innovation_chi2 = 60.0;
};

/// The filtered pose and its covariance (of a twist in that pose's frame, as the tracker's).
struct FilteredPose {
  Transform3 T_left_band = Transform3::Identity();
  Matrix6 covariance = Matrix6::Zero();
  bool restarted = false;  ///< this pose is the measurement itself: the filter started afresh
};

class PoseFilter {
 public:
  explicit PoseFilter(PoseFilterOptions options = {}) : options_(options) {}
  /// Takes the pose measured at `time` with its covariance; returns the filtered pose.
  FilteredPose update(Timestamp time, const Transform3& T_left_band, const Matrix6& covariance);
  /// Forgets the motion: the next pose starts afresh.
  void reset() { state_.reset(); }

 private:
  using Vector12 = Eigen::Matrix<double, 12, 1>;
  using Matrix12 = Eigen::Matrix<double, 12, 12>;
  struct State {
    Timestamp time;
    Transform3 T_left_band;
    Vector6 velocity;  ///< twist per second in the band's frame (rotation, then translation)
    Matrix12 covariance;
  };
  FilteredPose restart(Timestamp time, const Transform3& T_left_band, const Matrix6& covariance);

  PoseFilterOptions options_;
  std::optional<State> state_;
};

}  // namespace hx::vision
