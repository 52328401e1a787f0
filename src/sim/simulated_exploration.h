// SPDX-License-Identifier: MIT
/// @file A whole simulated exploration through the real pipeline: the simulated operator
/// calibrates the glove with pose holds, then traces the scenario; rendered stereo frames go
/// through the band tracker and simulated raw glove samples through the calibration, into the
/// same exploration pipeline a live session uses.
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
#include "explore/touch_guide.h"
#include "glove/calibration.h"
#include "glove/simulated_glove.h"
#include "hand/human_hand.h"
#include "hand/person.h"
#include "hand/urdf_hand.h"
#include "sim/operator.h"
#include "sim/scenario.h"
#include "sim/stereo_renderer.h"
#include "sim/touch_routine.h"
#include "vision/band_tracker.h"
#include "vision/frame_validator.h"

namespace hx::sim {

class SimulatedExploration final : public explore::Exploration {
 public:
  /// `seed` replaces the scenario's seed when given. A `recorder` sees everything as it
  /// happens. With a `playback`, the glove samples, the frames and the calibration poses come
  /// from a recording instead of the simulator; they go through the same pipeline.
  SimulatedExploration(Scenario scenario, Method method, std::optional<std::uint64_t> seed = std::nullopt,
                       explore::ExplorationRecorder* recorder = nullptr,
                       explore::ExplorationPlayback* playback = nullptr);

  /// Advances by one camera frame and the glove samples before it. False once the scenario's
  /// time is up, or the playback is over.
  bool step() override;
  /// Closes the session (Scenario::Calibration::closing_touches): the operator touches the
  /// sheet again, the calibration is solved again from all the touches, and the contacts are
  /// computed again on it. A replay takes the recorded closing touches.
  void close() override;
  Closing closing() const override { return closing_; }
  double duration_s() const override { return scenario_.duration_s; }
  std::string name() const override { return scenario_.name; }
  const explore::ExplorationPipeline& pipeline() const override { return *pipeline_; }
  const explore::ExplorationTruth* truth() const override { return &truth_; }
  shape::ShapeKind shapeKind() const override { return scenario_.shape; }
  const calibration::HandCalibration* handCalibration() const override {
    return hand_calibration_ ? &*hand_calibration_ : nullptr;
  }
  const hand::UrdfHand* robotHand() const override { return robot_ ? &*robot_ : nullptr; }
  /// The touch routine's prompts as the operator carried them out (empty without one).
  const std::vector<TouchPrompt>& touchPrompts() const { return touch_prompts_; }
  const Scenario& scenario() const { return scenario_; }
  /// The true touched geometry.
  const std::vector<explore::Segment>& truthGeometry() const { return truth_.geometry; }
  /// The contact points with their attributes, for export.
  PointCloud cloud() const;
  /// Guided (Scenario::Strategy::kGuided): what the guide said before each stroke after the first.
  const std::vector<explore::TouchAdvice>& adviceGiven() const { return advice_given_; }

 private:
  /// The calibration solved again from the routine's touches and `closing`, and the session
  /// recalibrated on it (ExplorationSession::recalibrated()); left as it was when the solver
  /// refuses (Closing::refused says why).
  void closeOn(const std::vector<calibration::Touch>& closing);
  /// A touch routine through a pipeline of its own: the operator touches the sheet's dots and
  /// the table, `touches` prompts drawn from `seed`; the touches for the solver. The routine
  /// starts at `start_s` on the exploration's clock; without it, it ends where the exploration
  /// starts (the routine after the held poses, on the held-pose calibration).
  std::vector<calibration::Touch> touchRoutine(const vision::BandSpec& band, const vision::StereoRig& rig,
                                               const SceneOptions& scene,
                                               const explore::PipelineOptions& options, int touches,
                                               std::uint64_t seed,
                                               std::optional<double> start_s = std::nullopt);

  Scenario scenario_;
  hand::HumanHand hand_;  ///< the model, what the pipeline knows
  /// Who explores: their own bones, their band where they strapped it; for a robot, its band's
  /// mount where it was assembled.
  hand::Person person_;
  /// Or a robot's hand (Scenario::robot), and where its drawing mounts the band on its wrist.
  std::optional<hand::UrdfHand> robot_;
  Transform3 T_band_wrist_mount_ = Transform3::Identity();
  /// Guided: before the operator's last stroke ends, the guide's advice for the next one, and
  /// the stroke the person traces for it; done once the guide says the object is known.
  void followGuide(double frame_time);
  /// The stroke the person traces for the advice, and per point the way the hand comes from:
  /// none where it leads to no surface the hand reaches.
  struct GuidedStroke {
    Stroke points;
    std::vector<Vector3> facing;
  };
  std::optional<GuidedStroke> guidedStroke(const explore::TouchAdvice& advice) const;
  /// The sweep's stroke next in turn, cut to a guided stroke's length.
  Stroke nextSweepStroke() const;
  void addStrokeTruth(const Stroke& stroke);
  std::optional<explore::TouchGuide> guide_;
  std::vector<explore::TouchAdvice> advice_given_;
  bool guide_done_ = false;
  /// The joint errors and true fingertips of the contacts added since the last call, into the truth.
  void addContactTruth();
  /// The robot's encoder readings and contacts at time t.
  glove::GloveSample encoderSample(Timestamp t, const OperatorState& state) const;
  std::unique_ptr<glove::GloveProfile> profile_;
  std::unique_ptr<glove::SimulatedGlove> glove_;
  std::unique_ptr<glove::GloveCalibration> calibration_;
  std::optional<calibration::HandCalibration> hand_calibration_;
  std::optional<hand::HandModel> calibrated_model_;  ///< the model with the touches' bones
  std::vector<TouchPrompt> touch_prompts_;
  // What closing the session needs: the scene and the pipeline the routine ran on, the held-pose
  // calibration it started from, and its touches (on the exploration's clock).
  SceneOptions scene_;
  std::optional<explore::PipelineOptions> routine_options_;
  std::optional<glove::GloveCalibration> held_pose_calibration_;
  std::vector<calibration::Touch> routine_touches_;
  bool closed_ = false;
  Closing closing_;
  // The routine's frames near a press, and how many of them the tracker found the band in:
  // when too few touches register, what the message says about why.
  long long routine_frames_ = 0, routine_frames_tracked_ = 0;
  std::unique_ptr<explore::ExplorationPipeline> pipeline_;
  std::unique_ptr<StereoRenderer> renderer_;
  std::unique_ptr<SimulatedOperator> operator_;
  explore::ExplorationTruth truth_;
  Transform3 T_world_left_;
  explore::ExplorationPlayback* playback_ = nullptr;
  explore::ExplorationRecorder* recorder_ = nullptr;
  long long frame_index_ = 0, glove_index_ = 0;
  double camera_phase_s_ = 0.0;
  std::size_t contacts_checked_ = 0;  // contacts whose joint error is in truth_
};

}  // namespace hx::sim
