// SPDX-License-Identifier: MIT
// Comparing contacts as replays must give them back: every bit of position, time, finger and
// quality, and, where both have one, the covariance to its last digits (it goes through sums
// whose rounding depends on where Eigen's buffers lie in memory; files older than the
// covariances have none).
#pragma once

#include "explore/exploration_session.h"

namespace hx::testing {

inline bool samePoints(const explore::ContactPoint& a, const explore::ContactPoint& b) {
  return a.p_world == b.p_world && a.time == b.time && a.finger == b.finger && a.quality == b.quality &&
         (!a.covariance_complete || !b.covariance_complete ||
          (a.covariance - b.covariance).norm() <= 1e-9 * a.covariance.norm());
}

}  // namespace hx::testing
