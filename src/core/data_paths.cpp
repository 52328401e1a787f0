// SPDX-License-Identifier: MIT
#include "core/data_paths.h"

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace hx {

std::filesystem::path modelsDirectory() {
  std::vector<std::filesystem::path> candidates;
  if (const char* env = std::getenv("HX_MODELS_DIR"); env != nullptr && *env != '\0')
    candidates.emplace_back(env);
  // Installed beside the program (a package may use another prefix than the build's).
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) candidates.push_back(program.parent_path().parent_path() / "share/haptic-explorer/models");
  candidates.emplace_back(HX_INSTALLED_MODELS_DIR);
  candidates.emplace_back(HX_SOURCE_MODELS_DIR);
  std::string searched;
  for (const auto& candidate : candidates) {
    if (std::filesystem::is_directory(candidate / "hand", error)) return candidate;
    searched += (searched.empty() ? "" : ", ") + candidate.string();
  }
  throw std::runtime_error("cannot find the models folder (searched " + searched +
                           "); set HX_MODELS_DIR to the models/ folder of Haptic Explorer");
}

std::filesystem::path modelFile(const std::string& relative) { return modelsDirectory() / relative; }

}  // namespace hx
