// SPDX-License-Identifier: MIT
// Comparing contacts as replays must give them back: every bit of position, time, finger and
// quality.
#pragma once

#include "explore/exploration_session.h"

namespace hx::testing {

inline bool samePoints(const explore::ContactPoint& a, const explore::ContactPoint& b) {
  return a.p_world == b.p_world && a.time == b.time && a.finger == b.finger && a.quality == b.quality;
}

}  // namespace hx::testing
