// SPDX-License-Identifier: MIT
// hx: the command-line face of Haptic Explorer. Each module's subcommands register
// themselves (commands.h); errors from the libraries are caught once, here, and shown to
// the person.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "commands.h"
#include "core/version.h"

int main(int argc, char** argv) {
  CLI::App app{std::string(hx::kProjectName) + " " + hx::kVersion +
                   ": a data glove and a stereo-tracked wristband as a 3D touch scanner",
               "hx"};
  app.set_version_flag("--version", std::string("hx ") + hx::kVersion);
  app.require_subcommand(0, 1);
  app.footer("Run 'hx SUBCOMMAND --help' for the options of a subcommand.");

  std::vector<hx::cli::Command> commands;
  for (auto& command : hx::cli::addHandCommands(app)) commands.push_back(std::move(command));
  for (auto& command : hx::cli::addGloveCommands(app)) commands.push_back(std::move(command));
  for (auto& command : hx::cli::addVisionCommands(app)) commands.push_back(std::move(command));
  for (auto& command : hx::cli::addExploreCommands(app)) commands.push_back(std::move(command));
  for (auto& command : hx::cli::addShapeCommands(app)) commands.push_back(std::move(command));
  for (auto& command : hx::cli::addRetargetCommands(app)) commands.push_back(std::move(command));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    // The most specific parsed command runs: commands are listed deepest first.
    for (const hx::cli::Command& command : commands) {
      if (command.app->parsed()) return command.run();
    }
    std::cout << app.help();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hx: error: " << e.what() << "\n";
    return 1;
  }
}
