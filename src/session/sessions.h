// SPDX-License-Identifier: MIT
/// @file Sessions assembled in one place, for the command line and the window alike: the
/// configuration that records a scenario or live devices, a recorded session opened for
/// replay (with its own method and calibrations or others), and the sessions of a folder that
/// did not end normally.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/method.h"
#include "explore/exploration.h"
#include "explore/live_exploration.h"
#include "glove/calibration.h"
#include "record/session_file.h"
#include "sim/scenario.h"

namespace hx::session {

/// The configuration that records a run of `scenario` (read from `scenario_file`, whose text
/// it keeps). Simulated frames are kept as rendered unless `frames` is given: a replay renders
/// them again and checks each one, and a minute takes megabytes, not a gigabyte.
/// @throws FileError when the scenario file cannot be read.
record::SessionConfig scenarioSessionConfig(const std::filesystem::path& scenario_file,
                                            const sim::Scenario& scenario, Method method, std::uint64_t seed,
                                            double duration_s,
                                            std::optional<record::FrameStorage> frames = std::nullopt);

/// The configuration that records `setup` (source live), with the text of its calibration
/// files. Frames are kept as `roi` unless `frames` is given (`full`; nothing can render a live
/// frame again).
/// @throws FileError naming a calibration file that cannot be read.
record::SessionConfig liveSessionConfig(const explore::LiveSetup& setup,
                                        std::optional<record::FrameStorage> frames = std::nullopt);

/// The setup a recorded live session was run with, with `method`; its calibrations come as
/// text (config.live.*_yaml), not as files.
explore::LiveSetup liveSetupOf(const record::SessionConfig& config, Method method);

struct ReplayOptions {
  std::optional<Method> method;  ///< the recorded one when not given
  /// Live sessions only: calibrations (their files' text) in place of the recorded ones. A
  /// glove or a hand calibration (by touch, calibration/hand_calibration_file.h), not both.
  std::optional<std::string> glove_calibration_yaml, hand_calibration_yaml, stereo_calibration_yaml;
};

/// A recorded session opened for replay: its playback, and the exploration that plays it
/// through the pipeline again.
struct Replay {
  std::unique_ptr<record::SessionPlayback> playback;
  std::unique_ptr<explore::Exploration> exploration;
};

/// Opens `file` for replay. A simulated session calibrates from its recorded poses with the
/// method chosen and renders the frames recorded as rendered again; a live one replays its
/// recorded samples and frames with its recorded calibrations or those given.
/// @throws FileError naming the file when it is not a readable session; std::invalid_argument
/// for new calibrations given for a simulated session.
Replay openReplay(const std::filesystem::path& file, const ReplayOptions& options = {});

/// A session file in a folder that did not end normally (a crash), with what it holds.
/// The simulated operator holding every calibration pose of `model` once, through a glove of
/// `profile` seeded with `seed` (`hx glove calibrate --simulate`).
std::vector<glove::PoseRecording> simulatedCalibrationPoses(const glove::GloveProfile& profile,
                                                            const hand::HandModel& model, std::uint64_t seed);

/// The simulated operator asked for one pose at a time (the window's calibration wizard):
/// each call holds the named pose once. `profile` and `model` must outlive the function.
std::function<glove::PoseRecording(const std::string& pose)> simulatedPoseTaker(
    const glove::GloveProfile& profile, const hand::HandModel& model);

struct IncompleteSession {
  std::filesystem::path file;
  record::SessionInfo info;
};

/// The *.hxsession files in `folder` that are incomplete, by name; files that are no
/// readable session are left out (hx session info says why). None for a folder that is not
/// there.
std::vector<IncompleteSession> incompleteSessions(const std::filesystem::path& folder);

}  // namespace hx::session
