// SPDX-License-Identifier: MIT
/// @file The session engine: glove samples and band poses, time-synchronised, become
/// fingertip contact points in the world.
///
/// The glove runs at about 100 Hz, the cameras at about 30 Hz. In the **best** mode every
/// glove sample is a fused update: the band pose is interpolated to the sample's time between
/// the two camera frames that bracket it (so samples wait for the next frame). In the
/// **paper** mode, as in the paper, each tracked camera frame is one fused update with the
/// latest glove sample, and only the index finger counts. Either way, while a fingertip's
/// (debounced) switch is closed, each fused update registers a point; an update from a lost
/// band, a stale pose or an invalid joint registers nothing and is counted instead.
///
/// One code path serves every source: simulated, recorded and live data all arrive as
/// GloveSample and TrackResult values.
#pragma once

#include <algorithm>
#include <array>
#include <deque>
#include <optional>
#include <vector>

#include "calibration/touch_calibration.h"
#include "core/method.h"
#include "core/transform.h"
#include "glove/calibration.h"
#include "glove/glove_sample.h"
#include "glove/sample_validator.h"
#include "hand/hand_model.h"
#include "vision/band_tracker.h"

namespace hx::explore {

/// One acquired point of the touched object.
/// What a fused band pose knows of its own error: its covariance (zero when the tracker gave
/// none), and the band's velocity as a twist in its frame (per second) with how long the pose's
/// time is uncertain by.
struct BandPoseUncertainty {
  Matrix6 covariance = Matrix6::Zero();
  bool covariance_known = false;
  Vector6 velocity = Vector6::Zero();
  double timing_sd_s = 0.0;
};

struct ContactPoint {
  Vector3 p_world = Vector3::Zero();
  hand::Finger finger = hand::Finger::kIndex;
  Timestamp time;
  Transform3 T_world_wrist = Transform3::Identity();
  double quality = 0.0;  ///< the tracker's quality of the band pose used
  hand::JointVector theta;
  /// What the point was computed from, so that a new calibration can compute it again: the
  /// glove's raw reading and the band's pose.
  Eigen::VectorXd raw;
  Transform3 T_world_band = Transform3::Identity();
  /// How uncertain `p_world` is (m^2, world frame), from what the session knows at the time:
  /// the band pose's covariance (the tracker's, blended between the two frames that bracket the
  /// sample) through the lever arm from the band to the fingertip; the band's motion over the
  /// time a frame's exposure leaves open; and, on a calibration by touch, its parameters'
  /// covariance through the kinematics' Jacobian.
  Matrix3 covariance = Matrix3::Zero();
  /// Whether every source of error gave its share to `covariance`. When one did not (a pose
  /// without the tracker's covariance, a calibration from held poses) the covariance is only
  /// what is left, too small to be trusted, and nothing exports it.
  bool covariance_complete = false;
  /// The touch it belongs to, counted from 1 over the session: a touch is one closing of one
  /// finger's switch (0: not known, as in a session file written before touches were counted).
  long long touch = 0;
  /// What the band pose knew of its error, kept so that a new calibration gives the contact's
  /// covariance again (ExplorationSession::recalibrated()).
  BandPoseUncertainty band_pose;
};

/// A fingertip where it passed without touching anything: free space, outside every object.
struct FreeSpacePoint {
  Vector3 p_world = Vector3::Zero();
  hand::Finger finger = hand::Finger::kIndex;
  Timestamp time;
};

struct SessionOptions {
  Method method = Method::kBest;
  /// A switch state counts once it has held this long.
  double debounce_s = 0.012;
  /// Two frames further apart than this do not bracket a sample: the pose is stale.
  double max_frame_gap_s = 0.1;
  Transform3 T_world_left = Transform3::Identity();  ///< the rig's placement
  Transform3 T_band_wrist = Transform3::Identity();  ///< the setup's band-to-wrist offset
  /// How far a frame's time may be from the middle of its exposure (sd): a camera driver's
  /// timestamps jitter by a few milliseconds (docs/exploration.md).
  double frame_time_sd_s = 0.002;
  /// How far a fingertip moves between two of the free-space points it leaves.
  double free_space_step_m = 0.005;
  /// The calibration by touch the session runs on, when there is one: its parameters'
  /// uncertainty goes into each contact's covariance. Must outlive the session.
  /// Its band keeps creeping at its `band_slip_mm_per_min`, so each contact's covariance
  /// grows with the session's time (docs/exploration.md).
  const calibration::HandCalibration* hand_calibration = nullptr;
};

/// Why updates registered no point although a switch was closed.
struct SessionCounters {
  long long glove_samples = 0, frames = 0, frames_lost = 0, fused_updates = 0, contacts = 0;
  long long rejected_lost_band = 0, rejected_stale_pose = 0, rejected_invalid_joint = 0;
  long long switch_transitions = 0;  ///< debounced
  /// Closings of the switch of a finger that counts (debounced): each starts a touch.
  long long touches = 0;
  long long bounces_filtered = 0;  ///< raw switch flips that did not hold
};

/// A running mean and maximum of a time difference, in milliseconds.
struct LagStatistic {
  long long count = 0;
  double sum_ms = 0.0, max_ms = 0.0;
  void add(double ms) {
    ++count;
    sum_ms += ms;
    max_ms = std::max(max_ms, ms);
  }
  double mean_ms() const { return count > 0 ? sum_ms / static_cast<double>(count) : 0.0; }
};

/// How far the sources lag each other, measured as their data arrive.
struct SyncStatistics {
  /// At each frame's arrival: the newest glove sample's time minus the frame's time; how far
  /// the camera stream (capture and tracking) runs behind the glove.
  LagStatistic frame_behind_glove;
  /// At each fused update: how far apart the glove sample and the band pose it used are in
  /// time. The paper's mode pairs a frame with the latest sample; ours interpolates (0).
  LagStatistic pose_offset;
  /// Ours: how long a glove sample waited for the frame after it, the latency the
  /// interpolation costs.
  LagStatistic sample_wait;
};

class ExplorationSession {
 public:
  ExplorationSession(const hand::HandModel& model, const glove::GloveCalibration& calibration,
                     SessionOptions options);

  /// Glove samples and track results in time order per source; they may interleave freely.
  void addGloveSample(const glove::GloveSample& sample);
  void addTrackResult(const vision::TrackResult& result);

  const std::vector<ContactPoint>& contacts() const { return contacts_; }
  /// Where the fingertips passed with their switches open, a point each time one has moved
  /// `SessionOptions::free_space_step_m` since its last.
  const std::vector<FreeSpacePoint>& freeSpace() const { return free_space_; }
  /// The hand model the contacts are computed on (with the calibration's bones, if any).
  const hand::HandModel& model() const { return model_; }
  const SessionCounters& counters() const { return counters_; }
  const SyncStatistics& sync() const { return sync_; }
  const glove::FaultCounts& gloveFaults() const { return validator_.counts(); }
  /// The latest fused state, for display: the wrist pose and the joint angles.
  const std::optional<Transform3>& lastWristPose() const { return last_T_world_wrist_; }
  const hand::JointVector& lastJointAngles() const { return last_theta_; }

  /// Closing the session: the calibration by touch (the session's model, glove calibration and
  /// `SessionOptions::hand_calibration`, changed in place by their owner) was solved again
  /// with touches after exploring, the last at `last_touch`, so the band's creep is seen from
  /// both ends of the session. Every contact is computed again from its glove reading and band
  /// pose, with the band where it had crept to at the contact's time, and its covariance gets
  /// the new calibration's share. The free-space points stay where they were found.
  void recalibrated(Timestamp last_touch);
  /// The last touch of the calibration that closed the session, if one did.
  const std::optional<Timestamp>& closedAt() const { return closed_at_; }

 private:
  struct Frame {
    Timestamp time;
    std::optional<Transform3> T_left_band;
    double quality = 0.0;
    std::optional<Matrix6> covariance;  ///< the tracker's, of the pose's twist in the band frame
  };
  void consume(const glove::GloveSample& sample, const Frame* before, const Frame* after, bool fuse);
  void fuse(const glove::GloveSample& sample, const glove::ValidatedSample& validated,
            const std::optional<Transform3>& T_left_band, double quality,
            const std::array<bool, hand::kFingerCount>& closed, const BandPoseUncertainty& uncertainty);
  bool fingerCounts(hand::Finger finger) const;
  bool calibrationKnown() const;
  /// The band-to-wrist transform at time t: the setup's, or once closed, where the band had
  /// crept to by then.
  Transform3 T_band_wrist(Timestamp t) const;
  /// A contact's whole covariance: its band pose's error carried to the fingertip at `p_band_tip`,
  /// and the calibration's share.
  Matrix3 contactCovariance(const ContactPoint& contact, const Vector3& p_band_tip) const;
  /// The calibration's share of a contact's covariance, with the band's creep since its last
  /// touch (or, once closed, the uncertainty of the creep the touches saw).
  Matrix3 calibrationCovariance(const ContactPoint& contact) const;

  const hand::HandModel& model_;
  const glove::GloveCalibration& calibration_;
  SessionOptions options_;
  glove::SampleValidator validator_;
  std::deque<glove::GloveSample> waiting_;
  std::optional<Frame> previous_frame_;
  std::vector<ContactPoint> contacts_;
  std::vector<FreeSpacePoint> free_space_;
  std::array<std::optional<Vector3>, hand::kFingerCount> last_free_;
  SessionCounters counters_;
  SyncStatistics sync_;
  std::optional<Timestamp> newest_glove_time_;
  // Debouncing, per finger: the accepted state, and a candidate state since when.
  std::array<bool, hand::kFingerCount> switch_state_{};
  std::array<std::optional<bool>, hand::kFingerCount> candidate_{};
  std::array<Timestamp, hand::kFingerCount> candidate_since_{};
  std::array<long long, hand::kFingerCount> touch_of_finger_{};  // the touch its switch is in
  std::optional<Timestamp> closed_at_;
  std::optional<Transform3> last_T_world_wrist_;
  hand::JointVector last_theta_;
};

}  // namespace hx::explore
