// SPDX-License-Identifier: MIT
/// @file What passes through a session, in the order it happens: for recording it as it
/// happens and for playing a recording back through the same pipeline.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "calibration/touch_calibration.h"
#include "core/clock.h"
#include "core/transform.h"
#include "explore/exploration_session.h"
#include "glove/calibration.h"
#include "glove/glove_sample.h"
#include "vision/colour_learning.h"
#include "vision/stereo_frame.h"

namespace hx::explore {

/// A robot's wrist pose from its arm's forward kinematics, in place of a tracked band.
struct WristPose {
  Timestamp time;
  Transform3 T_world_wrist = Transform3::Identity();
};

/// Sees a session's raw input and its contacts as they happen.
class ExplorationRecorder {
 public:
  virtual ~ExplorationRecorder() = default;
  /// The raw glove data of the calibration poses, before the exploration.
  virtual void calibrationPoses(const std::vector<glove::PoseRecording>& poses) = 0;
  /// The touches of a calibration by touch, after the poses; none when the session had none.
  virtual void calibrationTouches(const std::vector<calibration::Touch>& touches) = 0;
  /// The touches that closed the session after exploring (Exploration::close()); none when it
  /// was not closed by touches.
  virtual void closingTouches(const std::vector<calibration::Touch>& touches) = 0;
  /// A live session's world, found on the calibration sheet `sheet` before the session began:
  /// where the rig stands on the table. Not called when the world is the left camera's.
  virtual void worldOnSheet(const std::string& sheet, const Transform3& T_world_left) = 0;
  virtual void gloveSample(const glove::GloveSample& sample) = 0;
  /// A frame, once tracked: `read` is what the pipeline read of it (its regions are empty when
  /// the tracker did not run: a pose given by the simulator's truth); none when the frame check
  /// rejected it.
  virtual void frame(const vision::StereoFrame& frame, const std::optional<vision::FrameRead>& read) = 0;
  /// A wrist pose given in place of a frame (a robot's arm).
  virtual void wristPose(const WristPose& pose) = 0;
  /// The band's colours changed after the frame just recorded: learned or adapted to the light.
  virtual void bandColours(const vision::ColourChange& change) = 0;
  /// After each frame or wrist pose has been fused: `contacts[first_new..]` are the contacts it added,
  /// possibly none. A contact counts as acquired once this returns.
  virtual void contactsAdded(const std::vector<ContactPoint>& contacts, std::size_t first_new) = 0;
};

/// A recorded session's input, played back in the recorded order.
class ExplorationPlayback {
 public:
  using Event = std::variant<glove::GloveSample, vision::StereoFrame, WristPose>;
  virtual ~ExplorationPlayback() = default;
  virtual std::vector<glove::PoseRecording> calibrationPoses() = 0;
  /// The recorded touches; nothing when the recording predates them (its replay runs the
  /// touch routine again).
  virtual std::optional<std::vector<calibration::Touch>> calibrationTouches() = 0;
  /// The touches that closed the session; nothing when the recording predates them (its replay
  /// is not closed, as it was not).
  virtual std::optional<std::vector<calibration::Touch>> closingTouches() = 0;
  /// The next glove sample, frame or wrist pose; nothing at the end. A frame without images was
  /// recorded as rendered: the simulator renders it again and hands it to checkRendered().
  virtual std::optional<Event> next() = 0;
  /// @throws when `frame` is not the frame recorded under its index.
  virtual void checkRendered(const vision::StereoFrame& frame) = 0;
  /// Whether the session learned and adapted the band's colours (BandColourKeeper); sessions
  /// recorded before it could did not, and replay the same without.
  virtual bool learnsBandColours() const = 0;
  /// Whether the session's tracker took soft marker centres (vision::TrackerOptions); sessions
  /// recorded before it did not, and replay the same without.
  virtual bool softBlobCentres() const = 0;
};

}  // namespace hx::explore
