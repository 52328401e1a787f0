// SPDX-License-Identifier: MIT
#include "core/clock.h"

#include <cmath>
#include <ctime>

namespace hx {

Timestamp Timestamp::fromSeconds(double seconds) {
  return Timestamp(Duration(static_cast<std::int64_t>(std::llround(seconds * 1e9))));
}

double Timestamp::seconds() const { return toSeconds(since_start_); }

double toSeconds(Duration d) { return std::chrono::duration<double>(d).count(); }

SessionClock::SessionClock() : start_(std::chrono::steady_clock::now()) {}

Timestamp SessionClock::now() const {
  return Timestamp(std::chrono::duration_cast<Duration>(std::chrono::steady_clock::now() - start_));
}

void SessionClock::restart() { start_ = std::chrono::steady_clock::now(); }

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace hx
