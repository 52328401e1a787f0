// SPDX-License-Identifier: MIT
#include "sim/error_budget.h"

#include <algorithm>

#include "explore/exploration_summary.h"
#include "sim/simulated_exploration.h"

namespace hx::sim {

const char* errorSourceName(ErrorSource source) {
  switch (source) {
    case ErrorSource::kGloveNoise:
      return "glove_noise";
    case ErrorSource::kHeldPoses:
      return "held_poses";
    case ErrorSource::kBoneLengths:
      return "bone_lengths";
    case ErrorSource::kBandOffset:
      return "band_offset_and_slip";
    case ErrorSource::kTracking:
      return "tracking";
    case ErrorSource::kLag:
      return "lag";
  }
  return "?";
}

const char* errorSourceTitle(ErrorSource source) {
  switch (source) {
    case ErrorSource::kGloveNoise:
      return "glove noise";
    case ErrorSource::kHeldPoses:
      return "held-pose error";
    case ErrorSource::kBoneLengths:
      return "bone lengths";
    case ErrorSource::kBandOffset:
      return "band offset and slip";
    case ErrorSource::kTracking:
      return "tracking";
    case ErrorSource::kLag:
      return "lag";
  }
  return "?";
}

Scenario withoutError(Scenario scenario, ErrorSource source) {
  switch (source) {
    case ErrorSource::kGloveNoise:
      scenario.glove_noise_raw = 0.0;
      break;
    case ErrorSource::kHeldPoses:
      scenario.hold_sd_deg = 0.0;
      break;
    case ErrorSource::kBoneLengths:
      scenario.person.segment_sd_pct = 0.0;
      break;
    case ErrorSource::kBandOffset:
      scenario.person.band_offset_sd_mm = 0.0;
      scenario.person.band_offset_sd_deg = 0.0;
      scenario.person.band_slip_mm_per_min = 0.0;
      break;
    case ErrorSource::kTracking:
      scenario.band_pose_from_truth = true;
      break;
    case ErrorSource::kLag:
      scenario.frame_latency_s = 0.0;
      break;
  }
  return scenario;
}

std::vector<ErrorBudgetRun> errorBudget(const Scenario& scenario, Method method, std::uint64_t seed,
                                        double seconds,
                                        const std::function<void(const std::string&)>& progress) {
  std::vector<std::vector<ErrorSource>> plan{{}};
  for (ErrorSource source : kErrorSources) plan.push_back({source});
  plan.emplace_back(std::begin(kErrorSources), std::end(kErrorSources));

  std::vector<ErrorBudgetRun> runs;
  for (const std::vector<ErrorSource>& off : plan) {
    if (progress) {
      progress(off.empty()       ? std::string("as it is")
               : off.size() == 1 ? std::string("without ") + errorSourceTitle(off.front())
                                 : std::string("without any of them"));
    }
    Scenario run = scenario;
    for (ErrorSource source : off) run = withoutError(std::move(run), source);
    if (seconds > 0.0) run.duration_s = std::min(run.duration_s, seconds);
    SimulatedExploration exploration(std::move(run), method, seed);
    while (exploration.step()) {
    }
    const explore::ExplorationSummary summary = explore::summarize(exploration);
    runs.push_back({off, summary.simulation ? summary.simulation->truth.rms_m : 0.0, summary.points});
  }
  return runs;
}

}  // namespace hx::sim
