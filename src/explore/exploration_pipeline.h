// SPDX-License-Identifier: MIT
/// @file The one path that every exploration's data take, whatever their source (the
/// simulator, live devices, a recording): each glove sample goes into the session; each stereo
/// frame is checked, tracked (or rejected before the tracker) and fused; a recorder, when
/// there is one, sees all of it as it happens.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "explore/exploration_events.h"
#include "explore/exploration_session.h"
#include "glove/calibration.h"
#include "hand/hand_model.h"
#include "vision/band_spec.h"
#include "vision/band_tracker.h"
#include "vision/colour_learning.h"
#include "vision/frame_validator.h"
#include "vision/stereo_frame.h"
#include "vision/stereo_rig.h"

namespace hx::explore {

struct PipelineOptions {
  Method method = Method::kBest;
  Transform3 T_world_left = Transform3::Identity();  ///< where the rig stands in the world
  Transform3 T_band_wrist = Transform3::Identity();  ///< the setup's band-to-wrist offset
  /// The tracker's random seed (its initialization samples); the tracker's default if none.
  std::optional<std::uint64_t> tracker_seed;
  /// An error budget's switch, for simulated frames only: take each frame's true band pose
  /// (where the band is visible) instead of tracking it, so that the tracker adds no error.
  bool band_pose_from_truth = false;
  /// Follow the room's light: learn the band's colours when the band is lost a while, and adapt
  /// them as it is tracked (vision::BandColourKeeper).
  bool learn_band_colours = false;
  /// The band's colours are learned ones (a colours file): they adapt from the first frame.
  bool band_colours_learned = false;
  /// The tracker's marker centres from each pixel's share of marker colour; sessions recorded
  /// before it replay with labelled centres (vision::withLabelledCentres()).
  bool soft_blob_centres = true;
  /// The calibration by touch, for the contacts' covariance (SessionOptions); may be null.
  const calibration::HandCalibration* hand_calibration = nullptr;
};

class ExplorationPipeline {
 public:
  /// `model` and `calibration` must outlive the pipeline; `recorder` may be null.
  ExplorationPipeline(const hand::HandModel& model, const glove::GloveCalibration& calibration,
                      vision::BandSpec band, vision::StereoRig rig, const PipelineOptions& options,
                      ExplorationRecorder* recorder = nullptr);

  void addGloveSample(const glove::GloveSample& sample);
  /// Checks, tracks and fuses one stereo frame. A bad frame never reaches the tracker: it gives
  /// no pose, so no contact uses it. @return the index of the first contact this frame added
  /// (contacts().size() when none).
  std::size_t addFrame(vision::StereoFrame frame);
  /// A wrist pose given by a robot arm's forward kinematics, in place of a tracked band: it is
  /// fused as a band pose (T_world_band = T_world_wrist * T_band_wrist^-1), of full quality.
  /// Recorded as a frame is. @return as addFrame().
  std::size_t addWristPose(Timestamp time, const Transform3& T_world_wrist);

  Method method() const { return options_.method; }
  const ExplorationSession& session() const { return session_; }
  /// Closing the session after its calibration was solved again (ExplorationSession::recalibrated()).
  void recalibrated(Timestamp last_touch) { session_.recalibrated(last_touch); }
  const vision::StereoFrame& lastFrame() const { return last_frame_; }
  const vision::TrackResult& lastTrack() const { return last_track_; }
  bool learnsBandColours() const { return colour_keeper_.has_value(); }
  /// The colours the tracker segments with now: the band spec's, or as learned and adapted.
  const vision::BandColours& bandColours() const { return tracker_.colours(); }
  /// How the band's colours changed through the session, in order.
  const std::vector<vision::ColourChange>& colourChanges() const { return colour_changes_; }
  const vision::BandSpec& band() const { return band_; }
  const vision::StereoRig& rig() const { return rig_; }
  const vision::FrameCounters& frameCounters() const { return frame_validator_.counters(); }
  const glove::GloveCalibration& calibration() const { return calibration_; }
  const Transform3& T_world_left() const { return options_.T_world_left; }
  const Transform3& T_band_wrist() const { return options_.T_band_wrist; }

 private:
  PipelineOptions options_;
  const glove::GloveCalibration& calibration_;
  vision::BandSpec band_;
  vision::StereoRig rig_;
  vision::FrameValidator frame_validator_;
  vision::BandTracker tracker_;
  std::optional<vision::BandColourKeeper> colour_keeper_;
  std::vector<vision::ColourChange> colour_changes_;
  ExplorationSession session_;
  ExplorationRecorder* recorder_;
  vision::StereoFrame last_frame_;
  vision::TrackResult last_track_;
};

}  // namespace hx::explore
