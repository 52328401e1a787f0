// SPDX-License-Identifier: MIT
/// @file The real hx binary run as a user runs it, through the shell: for the command-line
/// tests, which are built with HX_CLI_BINARY naming the binary.
#pragma once

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace hx::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
};

/// Runs `hx ARGUMENTS` through /bin/sh (so quoted globs stay unexpanded) and collects its output.
inline CommandResult runHx(const std::string& arguments) {
  const std::string command = std::string(HX_CLI_BINARY) + " " + arguments + " 2>&1";
  CommandResult run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace hx::testing
