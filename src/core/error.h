// SPDX-License-Identifier: MIT
/// @file The error helpers for the three channels of STYLE.md: bad input throws, expected
/// outcomes are data in return values, and broken invariants are assertions.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hx {

/// Throws std::invalid_argument with the text "<where>: <what>", e.g.
/// `hx::forwardKinematics(): expected 26 joint angles, got 25`.
[[noreturn]] void throwInvalidArgument(std::string_view where, std::string_view what);

/// `expected N <things>, got M`, the house phrase for size mismatches.
std::string expectedGot(std::string_view expected, std::string_view got);

/// Where in a file a problem is: a line (1-based) for text, a byte offset for binary data.
struct FileLocation {
  std::filesystem::path file;
  std::optional<std::int64_t> line;
  std::optional<std::int64_t> byte_offset;
};

/// A malformed or unreadable file. what() reads "<file>:<line>: <message>" (or
/// "<file>: byte <offset>: <message>"), so a person can open the file at the right place.
class FileError : public std::runtime_error {
 public:
  FileError(FileLocation location, const std::string& message);

  const FileLocation& location() const { return location_; }
  /// The message without the location prefix.
  const std::string& reason() const { return reason_; }

 private:
  FileLocation location_;
  std::string reason_;
};

namespace detail {
[[noreturn]] void assertionFailed(const char* condition, const char* file, int line,
                                  std::string_view message);
}  // namespace detail

}  // namespace hx

/// A broken invariant is a bug: report it and abort, in every build type.
#define HX_ASSERT(condition, message)                                                           \
  do {                                                                                          \
    if (!(condition)) ::hx::detail::assertionFailed(#condition, __FILE__, __LINE__, (message)); \
  } while (false)
