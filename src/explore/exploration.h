// SPDX-License-Identifier: MIT
/// @file What the window and the command line see of a running exploration, whatever feeds
/// it: the simulator (simulated_exploration.h) or live devices and their recordings
/// (live_exploration.h).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "calibration/touch_calibration.h"
#include "core/triangle_mesh.h"
#include "explore/analysis.h"
#include "explore/exploration_pipeline.h"
#include "explore/exploration_session.h"
#include "explore/wrist_pose_source.h"
#include "glove/calibration.h"
#include "glove/glove_source.h"
#include "hand/person.h"
#include "hand/urdf_hand.h"
#include "shape/shape_fit.h"
#include "vision/band_spec.h"
#include "vision/band_tracker.h"
#include "vision/frame_validator.h"
#include "vision/stereo_frame.h"
#include "vision/stereo_rig.h"

namespace hx::explore {

/// One camera frame of a simulated session: what the tracker said and how far it was off.
struct TrackedFrame {
  double time_s = 0.0;
  vision::TrackingStatus status = vision::TrackingStatus::kLost;
  double quality = 0.0;
  bool band_visible = false;  ///< the truth: visible enough to track
  double position_error_mm = std::numeric_limits<double>::quiet_NaN();  ///< NaN when lost
  double rotation_error_deg = std::numeric_limits<double>::quiet_NaN();
  /// The true pose's squared Mahalanobis distance under the tracker's covariance
  /// (vision::poseErrorMahalanobisSq); NaN when lost or without a covariance (paper mode).
  double pose_mahalanobis_sq = std::numeric_limits<double>::quiet_NaN();
};

/// What only a simulation knows of an exploration, to measure it by: the object, and how far
/// the tracker and the glove were off.
struct ExplorationTruth {
  std::uint64_t seed = 0;
  std::vector<Segment> geometry;             ///< the true touched lines, world frame (m)
  bool solid = false;                        ///< a 3D object, not a flat printout
  TriangleMesh surface;                      ///< a 3D object's true surface (empty for a printout)
  std::vector<TrackedFrame> tracked_frames;  ///< every frame so far, in order
  /// The glove's squared joint errors (rad^2) over the joints it senses, at every contact, and
  /// their count.
  double joint_error_sum_rad2 = 0.0;
  long long joint_errors = 0;
  /// Per contact, in the session's order: where its fingertip truly was (world frame, m), at
  /// the contact's time, from the operator's own hand and wrist.
  std::vector<Vector3> contact_fingertips;
  /// Who explored: the spread the person was drawn from, and how far they were drawn from
  /// the model (bones' RMS difference, the band's offset at the start).
  struct Person {
    hand::PersonSpec spec;
    double bone_scale_rms_pct = 0.0;
    double band_offset_mm = 0.0;
    double band_offset_deg = 0.0;
  } person;
  /// Or a robot explored: its URDF, where its wrist pose came from ("band" or "given"), its
  /// encoders' step, its band mount's tolerance (sd per axis) and how far the mount truly was.
  struct Robot {
    std::string urdf;
    std::string wrist;
    double encoder_step_deg = 0.0;
    double band_mount_sd_mm = 0.0;
    double band_mount_sd_deg = 0.0;
    double band_mount_offset_mm = 0.0;
    double band_mount_offset_deg = 0.0;
  };
  std::optional<Robot> robot;
};

/// `truth.tracked_frames` as CSV:
/// time_s,status,quality,band_visible,position_error_mm,rotation_error_deg.
std::string trackingCsv(const ExplorationTruth& truth);

/// An exploration is a source of glove samples and stereo frames (the simulator, live
/// devices, a recording) feeding the one ExplorationPipeline.
class Exploration {
 public:
  virtual ~Exploration() = default;
  /// Takes the next camera frame and the glove samples before it. False at the end (a
  /// finished scenario, recording or file); a live source never ends by itself.
  virtual bool step() = 0;
  /// The exploration is over (its time is up, or the operator ended it): what it does to end.
  /// A calibration by touch is closed with touches on the sheet, and the contacts are computed
  /// again on it (ExplorationSession::recalibrated()): the simulator's operator makes them at
  /// once; a live session prompts them, and step() runs them while closingRunning(). Call once,
  /// before summarizing; later calls do nothing.
  virtual void close() {}
  /// Whether close() started something step() carries on (a live session's closing touches,
  /// which wait for the operator): step on until it returns false.
  virtual bool closingRunning() const { return false; }
  /// The planned length; 0 when open-ended.
  virtual double duration_s() const = 0;
  /// What is explored, for titles: the scenario, or the devices.
  virtual std::string name() const = 0;
  virtual const ExplorationPipeline& pipeline() const = 0;
  /// A live glove stream's own counters (malformed records, resyncs, disconnects); null for
  /// other sources.
  virtual const glove::SourceCounters* gloveStreamCounters() const { return nullptr; }
  /// The truth, in simulation only; null otherwise.
  virtual const ExplorationTruth* truth() const { return nullptr; }
  /// What the session's points are fitted with: a scenario's choice (a solid's
  /// superquadrics, a box traced along its edges as an upright box); a plane by default.
  virtual shape::ShapeKind shapeKind() const { return shape::ShapeKind::kPlane; }
  /// The calibration by touch the session runs on; null when it runs on held poses alone.
  virtual const calibration::HandCalibration* handCalibration() const { return nullptr; }
  /// The robot hand that explores, to draw in its place of the human hand; null for a person.
  virtual const hand::UrdfHand* robotHand() const { return nullptr; }
  /// A robot arm's wrist pose stream's counters, when it gives the wrist pose; null otherwise.
  virtual const WristSourceCounters* wristStreamCounters() const { return nullptr; }
  /// Whether the world is the table's frame, z up out of it with the table at z = 0 (a solid's
  /// fit then ends there): the simulator's, and a live session's found on the calibration
  /// sheet. A live session without one has the left camera's frame.
  virtual bool worldOnTable() const { return true; }
  /// How close() ended the session's calibration by touch: the touches after exploring it was
  /// solved again with (0: not closed), or why the solver refused them (the session then keeps
  /// the calibration it ran on).
  struct Closing {
    int touches = 0;
    std::string refused;
  };
  virtual Closing closing() const { return {}; }

  /// Session time so far: that of the last frame.
  double elapsed_s() const { return pipeline().lastFrame().time.seconds(); }
  Method method() const { return pipeline().method(); }
  const ExplorationSession& session() const { return pipeline().session(); }
  /// The last frame and its tracking result, for display.
  const vision::StereoFrame& lastFrame() const { return pipeline().lastFrame(); }
  const vision::TrackResult& lastTrack() const { return pipeline().lastTrack(); }
  const vision::BandSpec& band() const { return pipeline().band(); }
  const vision::StereoRig& rig() const { return pipeline().rig(); }
  /// What the frame check rejected and how many frames never came.
  const vision::FrameCounters& frameCounters() const { return pipeline().frameCounters(); }
  const glove::GloveCalibration& calibration() const { return pipeline().calibration(); }
  /// Where the rig stands in the world: the table's frame in simulation and for live devices
  /// that found the calibration sheet on it; the left camera's own (identity) otherwise.
  const Transform3& T_world_left() const { return pipeline().T_world_left(); }
};

}  // namespace hx::explore
