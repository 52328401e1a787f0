// SPDX-License-Identifier: MIT
#include "explore/exploration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/number_text.h"
#include "core/units.h"

namespace hx::explore {

std::string trackingCsv(const ExplorationTruth& truth) {
  std::string csv = "time_s,status,quality,band_visible,position_error_mm,rotation_error_deg\n";
  for (const TrackedFrame& frame : truth.tracked_frames) {
    csv += fixedText(frame.time_s, 4) + "," + vision::statusName(frame.status) + "," +
           fixedText(frame.quality, 3) + (frame.band_visible ? ",1," : ",0,");
    csv += std::isfinite(frame.position_error_mm)
               ? fixedText(frame.position_error_mm, 3) + "," + fixedText(frame.rotation_error_deg, 3) + "\n"
               : std::string(",\n");
  }
  return csv;
}

}  // namespace hx::explore
