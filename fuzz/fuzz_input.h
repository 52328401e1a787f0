// SPDX-License-Identifier: MIT
/// @file What every fuzz target shares: the readers take paths, so the fuzzer's bytes go to
/// a file first; and what a reader may do with bad input (throw a std::exception) is fine,
/// while a crash, a sanitizer report, a hang or an absurd allocation is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace hx::fuzz {

/// The bytes in a file of this process with the given name ending (".ply", ".yaml", ...).
inline std::filesystem::path inputFile(const std::uint8_t* data, std::size_t size,
                                       const std::string& ending) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("hx-fuzz-" + std::to_string(::getpid()) + ending);
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

}  // namespace hx::fuzz
