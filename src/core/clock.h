// SPDX-License-Identifier: MIT
/// @file Timestamps on the monotonic session clock, which starts at zero when a session
/// starts. Every sample, frame and contact carries one, so that sources can be aligned.
#pragma once

#include <chrono>
#include <compare>
#include <cstdint>
#include <string>

namespace hx {

using Duration = std::chrono::nanoseconds;

/// A point in time on the session clock: the time since the session started. Simulated and
/// recorded sources make their own timestamps; live sources take SessionClock::now().
class Timestamp {
 public:
  constexpr Timestamp() = default;
  constexpr explicit Timestamp(Duration since_start) : since_start_(since_start) {}
  static Timestamp fromSeconds(double seconds);

  constexpr Duration sinceStart() const { return since_start_; }
  constexpr std::int64_t nanoseconds() const { return since_start_.count(); }
  double seconds() const;

  constexpr auto operator<=>(const Timestamp&) const = default;
  constexpr Timestamp operator+(Duration d) const { return Timestamp(since_start_ + d); }
  constexpr Timestamp operator-(Duration d) const { return Timestamp(since_start_ - d); }
  constexpr Duration operator-(Timestamp other) const { return since_start_ - other.since_start_; }

 private:
  Duration since_start_{0};
};

/// Seconds as a double, for arithmetic such as interpolation weights.
double toSeconds(Duration d);

/// The wall-independent session clock (std::chrono::steady_clock), started at construction.
class SessionClock {
 public:
  SessionClock();
  /// The time since construction or the last restart().
  Timestamp now() const;
  void restart();

 private:
  std::chrono::steady_clock::time_point start_;
};

/// The wall-clock time now, UTC, as ISO 8601 to the second ("2026-12-13T10:40:29Z"): for
/// stamping files, never for measuring.
std::string utcNow();

}  // namespace hx
