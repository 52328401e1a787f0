// SPDX-License-Identifier: MIT
/// @file A live session's setup in and out of its session file's configuration: one place
/// for what the CLI, the window and the tests record and replay.
#pragma once

#include <string>

#include "explore/live_exploration.h"
#include "record/session_file.h"

namespace hx::record {

/// The configuration that records `setup` (source live, frames as PNG), with the text of its
/// calibration files. @throws FileError naming a calibration file that cannot be read.
SessionConfig liveSessionConfig(const explore::LiveSetup& setup, const std::string& tool_version);

/// The setup a recorded live session was run with, with `method`; its calibrations come as
/// text (config.live.*_yaml), not as files.
explore::LiveSetup liveSetupOf(const SessionConfig& config, explore::Method method);

}  // namespace hx::record
