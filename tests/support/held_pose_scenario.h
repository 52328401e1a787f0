// SPDX-License-Identifier: MIT
// A shipped scenario that calibrates from the held poses alone, for the tests of what does not
// depend on how the glove was calibrated (recording, replay, the window, the command line's
// contracts): the touch routine costs seconds a session, and these tests run many sessions.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "support/temporary_directory.h"

namespace hx::testing {

/// Writes NAME.yaml into a folder of the test program's: the shipped scenario NAME with
/// `calibration: {method: poses}`.
inline std::filesystem::path heldPoseScenario(const std::string& name) {
  static const TemporaryDirectory folder_of_program;
  const std::filesystem::path& folder = folder_of_program.path();
  std::string text = readFile(modelFile("scenarios/" + name + ".yaml"));
  const std::string touch = "calibration: {method: touch";
  const std::size_t at = text.find(touch);
  EXPECT_NE(at, std::string::npos) << "the shipped scenario " << name << " names no calibration";
  if (at != std::string::npos) text.replace(at, touch.size(), "calibration: {method: poses");
  std::filesystem::path file = folder / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

}  // namespace hx::testing
