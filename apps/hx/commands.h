// SPDX-License-Identifier: MIT
/// @file The subcommands of hx. Each module's commands register themselves on the app and
/// return the function that runs them once the command line is parsed.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

namespace hx::cli {

/// A parsed subcommand and what to run for it.
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

/// `hx hand` and `hx hand scale`.
std::vector<Command> addHandCommands(CLI::App& app);
/// `hx glove record` and `hx glove calibrate`.
std::vector<Command> addGloveCommands(CLI::App& app);
/// `hx track` and `hx stereo render`.
std::vector<Command> addVisionCommands(CLI::App& app);
/// `hx explore`, `hx convert`, `hx analyze`.
std::vector<Command> addExploreCommands(CLI::App& app);
/// `hx fit`.
std::vector<Command> addShapeCommands(CLI::App& app);
/// `hx retarget`.
std::vector<Command> addRetargetCommands(CLI::App& app);

}  // namespace hx::cli
