// SPDX-License-Identifier: MIT
#include "session/sessions.h"

#include <algorithm>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/version.h"
#include "sim/pose_hold.h"
#include "sim/simulated_exploration.h"

namespace hx::session {

record::SessionConfig scenarioSessionConfig(const std::filesystem::path& scenario_file,
                                            const sim::Scenario& scenario, Method method, std::uint64_t seed,
                                            double duration_s, std::optional<record::FrameStorage> frames) {
  record::SessionConfig config;
  config.scenario_name = scenario.name;
  config.scenario_yaml = readFile(scenario_file);
  config.method = method;
  config.seed = seed;
  config.duration_s = duration_s;
  config.tool_version = kVersion;
  config.frames = frames.value_or(record::FrameStorage::kRendered);
  return config;
}

record::SessionConfig liveSessionConfig(const explore::LiveSetup& setup) {
  record::SessionConfig config;
  config.source = record::SessionSource::kLive;
  config.scenario_name = "live";
  config.method = setup.method;
  config.tool_version = kVersion;
  config.frames = record::FrameStorage::kPng;
  config.live = {setup.glove,
                 setup.glove_profile,
                 setup.cameras,
                 setup.band.string(),
                 setup.frame_rate_hz,
                 setup.hand.length_m,
                 setup.hand.breadth_m,
                 setup.glove_calibration.empty() ? std::string() : readFile(setup.glove_calibration),
                 readFile(setup.stereo_calibration),
                 setup.hand_calibration.empty() ? std::string() : readFile(setup.hand_calibration)};
  return config;
}

explore::LiveSetup liveSetupOf(const record::SessionConfig& config, Method method) {
  explore::LiveSetup setup;
  setup.glove = config.live.glove;
  setup.glove_profile = config.live.glove_profile;
  setup.cameras = config.live.cameras;
  setup.band = config.live.band;
  setup.frame_rate_hz = config.live.frame_rate_hz;
  setup.hand = {config.live.hand_length_m, config.live.hand_breadth_m};
  setup.method = method;
  return setup;
}

Replay openReplay(const std::filesystem::path& file, const ReplayOptions& options) {
  Replay replay;
  replay.playback = std::make_unique<record::SessionPlayback>(file);
  const record::SessionConfig& config = replay.playback->info().config;
  const Method method = options.method.value_or(config.method);
  if (config.source == record::SessionSource::kLive) {
    // A new calibration replaces the recorded one; the recorded samples and frames stay. A
    // glove calibration given replaces a recorded hand calibration too, and the other way round.
    if (options.glove_calibration_yaml && options.hand_calibration_yaml) {
      throwInvalidArgument("hx::session::openReplay()",
                           "a glove calibration and a hand calibration: give one (a hand calibration holds "
                           "its own glove calibration)");
    }
    explore::LiveCalibrations calibrations{
        config.live.glove_calibration_yaml, config.live.hand_calibration_yaml,
        options.stereo_calibration_yaml.value_or(config.live.stereo_calibration_yaml)};
    if (options.glove_calibration_yaml)
      calibrations = {*options.glove_calibration_yaml, "", calibrations.stereo_yaml};
    if (options.hand_calibration_yaml)
      calibrations = {"", *options.hand_calibration_yaml, calibrations.stereo_yaml};
    replay.exploration = std::make_unique<explore::LiveExploration>(liveSetupOf(config, method), calibrations,
                                                                    *replay.playback);
    return replay;
  }
  if (options.glove_calibration_yaml || options.hand_calibration_yaml || options.stereo_calibration_yaml) {
    throwInvalidArgument("hx::session::openReplay()",
                         "new glove, hand or stereo calibrations are for live sessions; a simulated session "
                         "calibrates from its recorded poses and touches with the method given");
  }
  const std::string name = file.string() + " (its scenario)";
  sim::Scenario scenario =
      config.tool_version.starts_with("0.1.")   ? sim::parseScenarioOfVersion01(config.scenario_yaml, name)
      : config.tool_version.starts_with("0.2.") ? sim::parseScenarioOfVersion02(config.scenario_yaml, name)
                                                : sim::parseScenario(config.scenario_yaml, name);
  replay.exploration = std::make_unique<sim::SimulatedExploration>(std::move(scenario), method, config.seed,
                                                                   nullptr, replay.playback.get());
  return replay;
}

std::vector<IncompleteSession> incompleteSessions(const std::filesystem::path& folder) {
  std::vector<IncompleteSession> incomplete;
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) return incomplete;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    if (entry.path().extension() != ".hxsession") continue;
    try {
      record::SessionInfo info = record::readSessionInfo(entry.path());
      if (!info.complete) incomplete.push_back({entry.path(), std::move(info)});
    } catch (const std::exception&) {
      // Not a session (or not readable): nothing to recover from it.
    }
  }
  std::sort(incomplete.begin(), incomplete.end(),
            [](const IncompleteSession& a, const IncompleteSession& b) { return a.file < b.file; });
  return incomplete;
}

std::vector<glove::PoseRecording> simulatedCalibrationPoses(const glove::GloveProfile& profile,
                                                            const hand::HandModel& model,
                                                            std::uint64_t seed) {
  glove::SimulatedGloveOptions options;
  options.seed = seed;
  glove::SimulatedGlove glove(profile, model, options);
  std::mt19937_64 rng(seed + 1);
  return sim::simulateHeldPoses(glove, model, {}, rng);
}

std::function<glove::PoseRecording(const std::string& pose)> simulatedPoseTaker(
    const glove::GloveProfile& profile, const hand::HandModel& model) {
  const glove::SimulatedGloveOptions options;
  auto glove = std::make_shared<glove::SimulatedGlove>(profile, model, options);
  auto rng = std::make_shared<std::mt19937_64>(options.seed + 1);
  return [glove, rng, &model](const std::string& pose) {
    return sim::simulatePoseHold(*glove, model, pose, {}, *rng);
  };
}

}  // namespace hx::session
