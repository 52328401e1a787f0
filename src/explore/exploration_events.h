// SPDX-License-Identifier: MIT
/// @file What passes through a session, in the order it happens: for recording it as it
/// happens and for playing a recording back through the same pipeline.
#pragma once

#include <optional>
#include <variant>
#include <vector>

#include "calibration/touch_calibration.h"
#include "explore/exploration_session.h"
#include "glove/calibration.h"
#include "glove/glove_sample.h"
#include "vision/stereo_frame.h"

namespace hx::explore {

/// Sees a session's raw input and its contacts as they happen.
class ExplorationRecorder {
 public:
  virtual ~ExplorationRecorder() = default;
  /// The raw glove data of the calibration poses, before the exploration.
  virtual void calibrationPoses(const std::vector<glove::PoseRecording>& poses) = 0;
  /// The touches of a calibration by touch, after the poses; none when the session had none.
  virtual void calibrationTouches(const std::vector<calibration::Touch>& touches) = 0;
  virtual void gloveSample(const glove::GloveSample& sample) = 0;
  virtual void frame(const vision::StereoFrame& frame) = 0;
  /// After each frame has been fused: `contacts[first_new..]` are the contacts it added,
  /// possibly none. A contact counts as acquired once this returns.
  virtual void contactsAdded(const std::vector<ContactPoint>& contacts, std::size_t first_new) = 0;
};

/// A recorded session's input, played back in the recorded order.
class ExplorationPlayback {
 public:
  using Event = std::variant<glove::GloveSample, vision::StereoFrame>;
  virtual ~ExplorationPlayback() = default;
  virtual std::vector<glove::PoseRecording> calibrationPoses() = 0;
  /// The recorded touches; nothing when the recording predates them (its replay runs the
  /// touch routine again).
  virtual std::optional<std::vector<calibration::Touch>> calibrationTouches() = 0;
  /// The next glove sample or frame; nothing at the end. A frame without images was
  /// recorded as rendered: the simulator renders it again and hands it to checkRendered().
  virtual std::optional<Event> next() = 0;
  /// @throws when `frame` is not the frame recorded under its index.
  virtual void checkRendered(const vision::StereoFrame& frame) = 0;
};

}  // namespace hx::explore
