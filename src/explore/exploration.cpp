// SPDX-License-Identifier: MIT
#include "explore/exploration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/number_text.h"
#include "core/units.h"

namespace hx::explore {

std::string trackingCsv(const ExplorationTruth& truth) {
  std::string csv =
      "time_s,status,quality,band_visible,position_error_mm,rotation_error_deg,pose_mahalanobis_sq\n";
  const auto cell = [](double value, int decimals) {
    return std::isfinite(value) ? fixedText(value, decimals) : "";
  };
  for (const TrackedFrame& frame : truth.tracked_frames) {
    csv += fixedText(frame.time_s, 4) + "," + vision::statusName(frame.status) + "," +
           fixedText(frame.quality, 3) + (frame.band_visible ? ",1," : ",0,");
    csv += cell(frame.position_error_mm, 3) + "," + cell(frame.rotation_error_deg, 3) + "," +
           cell(frame.pose_mahalanobis_sq, 3) + "\n";
  }
  return csv;
}

}  // namespace hx::explore
