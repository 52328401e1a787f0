// SPDX-License-Identifier: MIT
/// @file A whole simulated exploration through the real pipeline: the simulated operator
/// calibrates the glove with pose holds, then traces the scenario; rendered stereo frames go
/// through the band tracker and simulated raw glove samples through the calibration, into the
/// same ExplorationSession a live session uses.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/point_cloud.h"
#include "explore/analysis.h"
#include "explore/exploration.h"
#include "explore/exploration_events.h"
#include "explore/exploration_session.h"
#include "glove/calibration.h"
#include "glove/simulated_glove.h"
#include "hand/human_hand.h"
#include "sim/operator.h"
#include "sim/scenario.h"
#include "sim/stereo_renderer.h"
#include "vision/band_tracker.h"
#include "vision/frame_validator.h"

namespace hx::explore {

/// One camera frame of a simulated session: what the tracker said and how far it was off.
struct TrackedFrame {
  double time_s = 0.0;
  vision::TrackingStatus status = vision::TrackingStatus::kLost;
  double quality = 0.0;
  bool band_visible = false;  ///< the truth: visible enough to track
  double position_error_mm = std::numeric_limits<double>::quiet_NaN();  ///< NaN when lost
  double rotation_error_deg = std::numeric_limits<double>::quiet_NaN();
};

class SimulatedExploration final : public Exploration {
 public:
  /// `seed` replaces the scenario's seed when given. A `recorder` sees everything as it
  /// happens. With a `playback`, the glove samples, the frames and the calibration poses come
  /// from a recording instead of the simulator; they go through the same pipeline.
  SimulatedExploration(sim::Scenario scenario, Method method,
                       std::optional<std::uint64_t> seed = std::nullopt,
                       ExplorationRecorder* recorder = nullptr, ExplorationPlayback* playback = nullptr);

  /// Advances by one camera frame and the glove samples before it. False once the scenario's
  /// time is up, or the playback is over.
  bool step() override;
  /// 0..1 of the scenario's duration.
  double progress() const;
  double elapsed_s() const override;
  double duration_s() const override { return scenario_.duration_s; }
  std::string name() const override { return scenario_.name; }
  Method method() const override { return method_; }
  const ExplorationSession& session() const override { return *session_; }
  const sim::Scenario& scenario() const { return scenario_; }
  const hand::HandModel& model() const { return hand_.model; }
  const glove::GloveCalibration& calibration() const override { return *calibration_; }
  /// The last frame rendered and its tracking result, for display.
  const vision::StereoFrame& lastFrame() const override { return last_frame_; }
  const vision::TrackResult& lastTrack() const override { return last_track_; }
  const vision::BandSpec& band() const override { return band_; }
  const vision::StereoRig& rig() const override { return rig_; }
  const vision::FrameCounters& frameCounters() const override { return frame_validator_->counters(); }
  /// The true touched geometry.
  std::vector<Segment> truthGeometry() const override;
  Transform3 T_world_left() const override { return T_world_left_; }
  /// The session report: points, plane fit, ground-truth error, rejections, tracking error.
  nlohmann::ordered_json report() const;
  /// The contact points with their attributes, for export.
  PointCloud cloud() const;
  /// Every frame so far, in order.
  const std::vector<TrackedFrame>& trackedFrames() const { return tracked_frames_; }
  /// trackedFrames() as CSV: time_s,status,quality,band_visible,position_error_mm,rotation_error_deg.
  std::string trackingCsv() const;

 private:
  sim::Scenario scenario_;
  Method method_;
  hand::HumanHand hand_;
  std::unique_ptr<glove::GloveProfile> profile_;
  std::unique_ptr<glove::SimulatedGlove> glove_;
  std::unique_ptr<glove::GloveCalibration> calibration_;
  vision::BandSpec band_;
  vision::StereoRig rig_;
  std::unique_ptr<sim::StereoRenderer> renderer_;
  std::unique_ptr<vision::BandTracker> tracker_;
  std::unique_ptr<vision::FrameValidator> frame_validator_;
  std::unique_ptr<sim::SimulatedOperator> operator_;
  std::unique_ptr<ExplorationSession> session_;
  Transform3 T_world_left_, T_band_wrist_;
  ExplorationRecorder* recorder_ = nullptr;
  ExplorationPlayback* playback_ = nullptr;
  long long frame_index_ = 0, glove_index_ = 0;
  double camera_phase_s_ = 0.0;
  vision::StereoFrame last_frame_;
  vision::TrackResult last_track_;
  std::vector<TrackedFrame> tracked_frames_;
  // Glove joint error over the sensed joints at every fused update, against the truth.
  double joint_error_sum_ = 0.0;
  long long joint_error_count_ = 0;
  std::size_t contacts_checked_ = 0;
};

}  // namespace hx::explore
