// SPDX-License-Identifier: MIT
/// @file An error budget: the same simulated session (scenario, method, seed) run again with
/// one source of error switched off at a time, so that the error each one costs, and so the
/// next lever, shows.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/method.h"
#include "sim/scenario.h"

namespace hx::sim {

/// The sources a simulated session's error comes from.
enum class ErrorSource {
  kGloveNoise,  ///< the glove's sensor noise (`glove.noise_raw`)
  kHeldPoses,   ///< how far the operator's calibration poses are from the model's (`calibration_hold_sd_deg`)
  kBoneLengths,  ///< the person's bones against the model's (`person.segment_sd_pct`)
  kBandOffset,   ///< where the band sits and how it slips (`person.band_offset_sd_*`, `band_slip_mm_per_min`)
  kTracking,     ///< the band tracker's error: the pipeline takes the true band pose instead
  kLag,          ///< the frames' latency behind the glove (`noise.frame_latency_ms`)
};
inline constexpr ErrorSource kErrorSources[] = {ErrorSource::kGloveNoise,  ErrorSource::kHeldPoses,
                                                ErrorSource::kBoneLengths, ErrorSource::kBandOffset,
                                                ErrorSource::kTracking,    ErrorSource::kLag};
/// "glove_noise", "held_poses", "bone_lengths", "band_offset_and_slip", "tracking", "lag".
const char* errorSourceName(ErrorSource source);
/// "glove noise", "held-pose error", ...: for people.
const char* errorSourceTitle(ErrorSource source);

/// The scenario with `source` switched off; everything else, the seed's draws included, stays.
Scenario withoutError(Scenario scenario, ErrorSource source);

struct ErrorBudgetRun {
  std::vector<ErrorSource> off;  ///< none: the session as it is; every source: none left
  double truth_rms_m = 0.0;      ///< the contacts' error against the true geometry
  std::size_t points = 0;
};

/// The session as it is, then with each source off, then with all of them off.
/// `seconds` > 0 cuts every run to that long. `progress` hears each run's title as it starts.
std::vector<ErrorBudgetRun> errorBudget(const Scenario& scenario, Method method, std::uint64_t seed,
                                        double seconds = 0.0,
                                        const std::function<void(const std::string&)>& progress = {});

}  // namespace hx::sim
