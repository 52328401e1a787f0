// SPDX-License-Identifier: MIT
/// @file What the window and the command line see of a running exploration, whatever feeds
/// it: the simulator (simulated_exploration.h) or live devices and their recordings
/// (live_exploration.h).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "explore/analysis.h"
#include "explore/exploration_session.h"
#include "glove/calibration.h"
#include "vision/band_spec.h"
#include "vision/band_tracker.h"
#include "vision/frame_validator.h"
#include "vision/stereo_frame.h"
#include "vision/stereo_rig.h"

namespace hx::explore {

class Exploration {
 public:
  virtual ~Exploration() = default;
  /// Takes the next camera frame and the glove samples before it. False at the end (a
  /// finished scenario, recording or file); a live source never ends by itself.
  virtual bool step() = 0;
  /// Session time so far: that of the last frame.
  virtual double elapsed_s() const = 0;
  /// The planned length; 0 when open-ended.
  virtual double duration_s() const = 0;
  /// What is explored, for titles: the scenario, or the devices.
  virtual std::string name() const = 0;
  virtual Method method() const = 0;
  virtual const ExplorationSession& session() const = 0;
  /// The last frame and its tracking result, for display.
  virtual const vision::StereoFrame& lastFrame() const = 0;
  virtual const vision::TrackResult& lastTrack() const = 0;
  virtual const vision::BandSpec& band() const = 0;
  virtual const vision::StereoRig& rig() const = 0;
  /// What the frame check rejected and how many frames never came.
  virtual const vision::FrameCounters& frameCounters() const = 0;
  virtual const glove::GloveCalibration& calibration() const = 0;
  /// Where the rig stands in the world: the table's frame in simulation; the left camera's
  /// own (identity) for live devices, which have no table calibration.
  virtual Transform3 T_world_left() const { return Transform3::Identity(); }
  /// The true touched geometry, known in simulation only.
  virtual std::vector<Segment> truthGeometry() const { return {}; }
};

/// What every exploration reports (report.json): the points and their plane, the rejected
/// contacts and why, tracking, camera frames, glove, fused updates and sync. A simulation
/// adds its truth (SimulatedExploration::report()).
nlohmann::ordered_json explorationReport(const Exploration& exploration);

/// `value` to a multiple of `step`, printed as the short decimal it is (9.216, not 9.216000000000001).
double roundTo(double value, double step);

}  // namespace hx::explore
