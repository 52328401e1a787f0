// SPDX-License-Identifier: MIT
#include "explore/exploration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/units.h"

namespace hx::explore {

std::string trackingCsv(const ExplorationTruth& truth) {
  std::string csv = "time_s,status,quality,band_visible,position_error_mm,rotation_error_deg\n";
  char line[160];
  for (const TrackedFrame& frame : truth.tracked_frames) {
    if (std::isfinite(frame.position_error_mm)) {
      std::snprintf(line, sizeof line, "%.4f,%s,%.3f,%d,%.3f,%.3f\n", frame.time_s,
                    vision::statusName(frame.status), frame.quality, frame.band_visible ? 1 : 0,
                    frame.position_error_mm, frame.rotation_error_deg);
    } else {
      std::snprintf(line, sizeof line, "%.4f,%s,%.3f,%d,,\n", frame.time_s, vision::statusName(frame.status),
                    frame.quality, frame.band_visible ? 1 : 0);
    }
    csv += line;
  }
  return csv;
}

}  // namespace hx::explore
