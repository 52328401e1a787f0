// SPDX-License-Identifier: MIT
#include "session/sessions.h"

#include <algorithm>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/version.h"
#include "hand/urdf_hand.h"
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

record::SessionConfig liveSessionConfig(const explore::LiveSetup& setup,
                                        std::optional<record::FrameStorage> frames) {
  record::SessionConfig config;
  config.source = record::SessionSource::kLive;
  config.scenario_name = "live";
  config.method = setup.method;
  config.tool_version = kVersion;
  config.frames = frames.value_or(record::FrameStorage::kRoi);
  record::SessionConfig::Live& live = config.live;
  live.glove = setup.glove;
  live.glove_profile = setup.glove_profile;
  live.cameras = setup.cameras;
  live.band = setup.band.string();
  live.frame_rate_hz = setup.frame_rate_hz;
  live.hand_length_m = setup.hand.length_m;
  live.hand_breadth_m = setup.hand.breadth_m;
  const auto text = [](const std::filesystem::path& file) {
    return file.empty() ? std::string() : readFile(file);
  };
  live.glove_calibration_yaml = text(setup.glove_calibration);
  live.stereo_calibration_yaml = text(setup.stereo_calibration);
  live.hand_calibration_yaml = text(setup.hand_calibration);
  live.band_colours_yaml = text(setup.band_colours);
  if (!setup.urdf.empty()) {
    live.urdf = setup.urdf.string();
    live.urdf_text = readFile(setup.urdf);
    // Its fingertips as links, so that the recorded text alone rebuilds the hand.
    const std::array<std::string, hand::kFingerCount> tips = hand::fingertipLinksOf(setup.urdf, setup.tips);
    for (std::size_t f = 0; f < tips.size(); ++f) live.tips += (f == 0 ? "" : ",") + tips[f];
    live.wrist = setup.wrist;
    live.contact_threshold = setup.contact_threshold;
  }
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
  setup.urdf = config.live.urdf;
  setup.tips = config.live.tips;
  setup.wrist = config.live.wrist;
  setup.contact_threshold = config.live.contact_threshold;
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
    // The band's colours are the room's light, not a calibration: they stay with any other. So
    // does the world found on the sheet (its frames were not recorded).
    explore::LiveCalibrations calibrations{
        config.live.glove_calibration_yaml,
        config.live.hand_calibration_yaml,
        options.stereo_calibration_yaml.value_or(config.live.stereo_calibration_yaml),
        config.live.urdf_text,
        config.live.band_colours_yaml,
        config.live.T_world_left};
    if (!config.live.urdf.empty() && (options.glove_calibration_yaml || options.hand_calibration_yaml)) {
      throwInvalidArgument(
          "hx::session::openReplay()",
          "a robot's session needs no glove or hand calibration: its encoders read its joints");
    }
    if (options.glove_calibration_yaml) {
      calibrations.glove_yaml = *options.glove_calibration_yaml;
      calibrations.hand_yaml.clear();
    }
    if (options.hand_calibration_yaml) {
      calibrations.glove_yaml.clear();
      calibrations.hand_yaml = *options.hand_calibration_yaml;
    }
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
