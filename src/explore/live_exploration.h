// SPDX-License-Identifier: MIT
/// @file An exploration from devices: a data glove (serial, UDP, or a CSV recording of one)
/// and a stereo camera pair (live cameras, videos or image sequences), with a glove
/// calibration file and a stereo calibration file. The same frame check, tracker and session
/// as in simulation; recorded as it happens, and replayed from its recording.
///
/// The world frame of a live session is the table's when the calibration sheet lies on it in
/// view (the cameras find it in the first frames, before the hand comes in): z up out of the
/// sheet, its lower left corner the origin. Without a sheet it is the left camera's: the plane
/// fit and its sigma do not depend on it, but a solid's fit then knows no table. A hand
/// calibration (by touch) replaces the glove calibration, the default band offset and the
/// model's bones.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "calibration/hand_calibration_file.h"
#include "explore/exploration.h"
#include "explore/exploration_events.h"
#include "explore/touch_collector.h"
#include "explore/wrist_pose_source.h"
#include "glove/calibration.h"
#include "glove/glove_source.h"
#include "hand/human_hand.h"
#include "hand/urdf_hand.h"
#include "vision/calibration_sheet.h"
#include "vision/frame_source.h"

namespace hx::explore {

/// What to open, as the window's "Live devices" dialog and `hx explore --live` take it.
struct LiveSetup {
  /// glove::openGloveDevice(): csv:FILE, cyberglove:DEVICE[@BAUD], cyberglove-poll:DEVICE,
  /// ascii:DEVICE or udp:[ADDRESS:]PORT[,from=HOST].
  std::string glove;
  std::string glove_profile = "paper-23";   ///< a shipped profile or a file
  std::filesystem::path glove_calibration;  ///< from hx glove calibrate or the window's wizard
  /// Or a calibration by touch (hx explore --out writes one): the glove calibration it holds,
  /// its band offset and its bones in place of the defaults.
  std::filesystem::path hand_calibration;
  /// Cameras: "LEFT,RIGHT" as device numbers (0,1), video files, or images as
  /// vision::openImageSequence() takes them (patterns L_%04d.png, globs, lists; paired by
  /// number, at `frame_rate_hz`).
  std::string cameras;
  double frame_rate_hz = 30.0;                         ///< image sequences only
  std::filesystem::path stereo_calibration;            ///< OpenCV YAML, ROS camera_info pairs are not taken
  std::filesystem::path band = "wristband/band.yaml";  ///< relative to models/ unless absolute
  /// The band's colours in this room (hx band learn-colours) in place of the band spec's.
  std::filesystem::path band_colours;
  /// The calibration sheet lying on the table (a shipped one's name, a4, or a spec file): the
  /// session's world is its frame. Empty: the left camera's frame.
  std::string sheet;
  /// Calibration by touch before the session, on the sheet: the operator is prompted "dot 7,
  /// ring finger" (onTouchRoutine()) `touches` times, the touches calibrate the glove, the band
  /// offset and the bones from the glove calibration of the held poses, and the session goes on
  /// with the result. Needs `sheet` and `glove_calibration`.
  struct TouchRoutine {
    int touches = 30;
    std::uint64_t seed = 1;          ///< the prompts' order (planTouches())
    double prompt_timeout_s = 20.0;  ///< a prompt not pressed for this long is skipped
    /// After exploring (close()), the operator is prompted this many touches more, and the
    /// calibration is solved again from all the touches: the band's creep over the session is
    /// then seen from both ends, and every contact is computed again on it. 0: not closed.
    int closing_touches = 0;
  };
  /// What hx explore --live and the window's live dialog prompt to close a session, unless told.
  static constexpr int kDefaultClosingTouches = 12;
  std::optional<TouchRoutine> touch_routine;
  Method method = Method::kBest;
  hand::HandDimensions hand;  ///< the operator's hand (hx hand scale); the model's default otherwise
  /// A robot hand instead of a person's: its URDF. The glove is then its encoders (degrees, a
  /// column or `name=value` per joint, glove/encoders.h) and needs no calibration; the profile
  /// and the calibrations above are not used.
  std::filesystem::path urdf;
  std::string tips;  ///< its fingertip links, thumb first (LINK,...); its sidecar's when empty
  /// The robot's wrist pose from its arm, explore::openWristPoseSource(): csv:FILE (as hx
  /// retarget writes one) or udp:[ADDRESS:]PORT. The cameras, the stereo calibration and the
  /// band are then not used. Empty: the band on the wrist, tracked by the cameras.
  std::string wrist;
  /// The robot's contact channels as efforts (`<finger>_effort`: a fingertip force sensor or
  /// a motor's torque), a finger touching at or above this, in their unit; switches
  /// (`<finger>_contact`, 0 or 1) when not given.
  std::optional<double> contact_threshold;
};

/// A recorded live session's calibrations, as their files' text: the glove calibration or the
/// hand calibration (one of them empty), and the stereo calibration (empty for a robot whose
/// wrist pose was given). A robot's URDF as recorded, too: its file is read when it still holds
/// that text (its meshes are then found), the recorded text otherwise.
struct LiveCalibrations {
  std::string glove_yaml, hand_yaml, stereo_yaml;
  std::string urdf_text;
  std::string band_colours_yaml;  ///< the learned colours the session ran with; empty: the spec's
  /// Where the rig stood on the table, found on the calibration sheet; none: the left
  /// camera's frame was the world.
  std::optional<Transform3> T_world_left;
};

/// The stereo source a camera spec names. @throws std::invalid_argument for a spec that is
/// not two comma-separated parts; what the opener throws when a part cannot be opened.
std::unique_ptr<vision::StereoSource> openCameras(const std::string& spec, double frame_rate_hz);
/// The band the setup names (relative to models/ unless absolute), with its colours file's
/// colours when it names one.
vision::BandSpec bandSpecOf(const LiveSetup& setup);

class LiveExploration final : public Exploration {
 public:
  /// Opens the devices and reads the calibrations. @throws naming the file or device that
  /// failed and what was expected; nothing is left open then.
  LiveExploration(const LiveSetup& setup, ExplorationRecorder* recorder = nullptr);
  /// Replays a recorded live session: `playback` gives the samples and frames in the
  /// recorded order; the calibrations come as their files' text.
  LiveExploration(const LiveSetup& setup, const LiveCalibrations& calibrations,
                  ExplorationPlayback& playback);
  ~LiveExploration() override;

  bool step() override;

  double duration_s() const override { return 0.0; }
  std::string name() const override { return name_; }
  const ExplorationPipeline& pipeline() const override { return *pipeline_; }
  /// None in a replay.
  const glove::SourceCounters* gloveStreamCounters() const override {
    return glove_ ? &glove_->counters() : nullptr;
  }
  const calibration::HandCalibration* handCalibration() const override {
    return hand_calibration_ ? &*hand_calibration_ : nullptr;
  }
  const hand::UrdfHand* robotHand() const override { return robot_ ? &*robot_ : nullptr; }
  const WristSourceCounters* wristStreamCounters() const override {
    return wrist_ ? &wrist_->counters() : nullptr;
  }
  bool worldOnTable() const override { return T_world_left_.has_value(); }
  /// How the sheet was found, when this session found it (not in a replay).
  const std::optional<vision::SheetWorld>& sheetWorld() const { return sheet_world_; }
  /// While the touch routine runs (LiveSetup::touch_routine), what it says to the operator,
  /// a line at a time: the prompts ("touch 3 of 30: dot 7, ring finger"), each touch made or
  /// skipped, a wrong finger, and the calibration at the end.
  void onTouchRoutine(std::function<void(const std::string& line)> show) { show_routine_ = std::move(show); }
  /// The routine, while it runs and after (its current() is then none); none without one.
  /// While it runs pipeline() is the routine's, on the held poses' calibration, and records
  /// nothing; the session's starts after it, on the calibration by touch.
  const TouchCollector* touchRoutine() const { return touch_routine_ ? &*touch_routine_ : nullptr; }
  bool touchRoutineRunning() const { return touch_routine_ && touch_routine_->current() != nullptr; }
  /// The operator cannot make the prompted touch (the dot out of reach, the band hidden): on to
  /// the next prompt from the next frame, as when its time is up. Nothing outside the routine.
  void skipTouch() { skip_requested_ = touchRoutineRunning() || closingRunning(); }
  /// Starts the closing touches (LiveSetup::TouchRoutine::closing_touches), prompted through
  /// onTouchRoutine() as the routine's were; step() then runs them and ends once they are made,
  /// the contacts computed again. Nothing without closing touches, or in a replay (closed on
  /// its recorded closing touches from its start).
  void close() override;
  bool closingRunning() const override { return closing_ && closing_->current() != nullptr; }
  /// The closing touches, while they run and after (as touchRoutine()); none before close().
  const TouchCollector* closingRoutine() const { return closing_ ? &*closing_ : nullptr; }
  Closing closing() const override { return closing_result_; }

 private:
  // The hand (a person's or the robot's) and the glove profile of `setup`; the constructors
  // above open the rest.
  struct HandAndProfile {};
  LiveExploration(const LiveSetup& setup, HandAndProfile, const std::string& urdf_text = {});
  // The hand calibration if there is one, the glove calibration file otherwise.
  void useCalibrations(std::optional<calibration::HandCalibration> hand_calibration,
                       const std::filesystem::path& glove_calibration);
  // On the calibrations above, seeing through `rig`, in the world found on the sheet if any.
  void startPipeline(vision::StereoRig rig, ExplorationRecorder* recorder);
  // A robot hand: its exact encoder calibration, its band mount, and its wrist pose source.
  void startRobot(ExplorationRecorder* recorder);
  // A robot hand's pipeline: its exact encoder calibration and its band mount; the rig is
  // `stereo_calibration`'s, or a placeholder when the wrist pose is given without one.
  void startRobotPipeline(const std::filesystem::path& stereo_calibration, ExplorationRecorder* recorder);
  /// Whether the pipeline learns and adapts the band's colours (PipelineOptions).
  bool learnsBandColours() const;
  /// Opens the cameras, checks their size against `rig`, and finds the world on the sheet
  /// when the setup names one.
  void openCamerasFor(const vision::StereoRig& rig, const std::filesystem::path& stereo_calibration);
  void addSamplesUpTo(Timestamp time);
  // The touch routine: its prompts on the sheet (the world's frame), on a pipeline that
  // records nothing; after each frame, the touches it brought; at the end, the calibration.
  void startTouchRoutine(const vision::StereoRig& rig);
  void touchRoutineFrame(std::size_t first_new, Timestamp now);
  void finishTouchRoutine();
  // A routine's frame: the touches `routine` took from `pipeline`'s contacts, what is said of
  // them, and the next prompt; `prefix` names the routine in what is said ("closing touch").
  void routineFrame(TouchCollector& routine, const ExplorationPipeline& pipeline, const std::string& prefix,
                    std::size_t first_new, Timestamp now);
  // The closing touches made: recorded, the calibration solved again from them and the routine's,
  // the session's contacts computed again.
  void finishClosing();
  void closeOn(const std::vector<calibration::Touch>& closing);
  std::unique_ptr<ExplorationPipeline> makePipeline(vision::StereoRig rig,
                                                    ExplorationRecorder* recorder) const;
  // What the devices feed: the closing touches' pipeline while they run, the session's otherwise.
  ExplorationPipeline& fed() { return closing_pipeline_ ? *closing_pipeline_ : *pipeline_; }
  // The calibration by touch from the glove calibration in use, the session's from here on.
  void calibrateOnTouches(const std::vector<calibration::Touch>& touches);
  /// "live: glove ..., cameras ...": a glove session's devices, as its name and provenance say.
  std::string gloveSessionName() const;
  void say(const std::string& line) const {
    if (show_routine_) show_routine_(line);
  }

  LiveSetup setup_;
  std::string name_;
  hand::HumanHand hand_;
  std::optional<hand::UrdfHand> robot_;
  std::unique_ptr<glove::GloveProfile> profile_;
  std::unique_ptr<glove::GloveCalibration> calibration_;
  std::optional<calibration::HandCalibration> hand_calibration_;
  std::optional<hand::HandModel> calibrated_model_;  // the hand calibration's bones
  std::unique_ptr<ExplorationPipeline> pipeline_;
  SessionClock clock_;
  std::unique_ptr<vision::StereoSource> cameras_;
  std::unique_ptr<glove::GloveSource> glove_;
  std::unique_ptr<WristPoseSource> wrist_;
  std::optional<glove::GloveSample> pending_sample_;  // read ahead of the frame it follows
  std::optional<Transform3> T_world_left_;            // on the sheet; none: the left camera's frame
  std::optional<vision::SheetWorld> sheet_world_;
  ExplorationPlayback* playback_ = nullptr;
  ExplorationRecorder* recorder_ = nullptr;
  std::optional<vision::StereoRig> rig_;  // kept for the session's pipeline after the routine
  // Closing: the held poses' glove calibration the routine started from, the routine's touches,
  // and while they run, the closing touches and their pipeline (which records nothing).
  std::optional<glove::GloveCalibration> held_pose_calibration_;
  std::vector<calibration::Touch> routine_touches_;
  std::optional<TouchCollector> closing_;
  std::unique_ptr<ExplorationPipeline> closing_pipeline_;
  Closing closing_result_;
  bool closed_ = false;
  std::optional<TouchCollector> touch_routine_;
  std::optional<std::size_t> announced_;  // the prompt last shown
  Timestamp prompt_shown_;
  bool skip_requested_ = false;
  std::function<void(const std::string&)> show_routine_;
};

}  // namespace hx::explore
