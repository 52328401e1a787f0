// SPDX-License-Identifier: MIT
#include "record/live_session.h"

#include "core/atomic_file.h"

namespace hx::record {

SessionConfig liveSessionConfig(const explore::LiveSetup& setup, const std::string& tool_version) {
  SessionConfig config;
  config.source = "live";
  config.scenario_name = "live";
  config.method = explore::methodName(setup.method);
  config.tool_version = tool_version;
  config.frames = "png";  // nothing can render a live frame again
  config.live = {setup.glove,
                 setup.glove_profile,
                 setup.cameras,
                 setup.band.string(),
                 setup.frame_rate_hz,
                 setup.hand.length_m,
                 setup.hand.breadth_m,
                 readFile(setup.glove_calibration),
                 readFile(setup.stereo_calibration)};
  return config;
}

explore::LiveSetup liveSetupOf(const SessionConfig& config, explore::Method method) {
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

}  // namespace hx::record
