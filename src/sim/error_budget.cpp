// SPDX-License-Identifier: MIT
#include "sim/error_budget.h"

#include <algorithm>

#include "explore/exploration_summary.h"
#include "sim/simulated_exploration.h"

namespace hx::sim {

namespace {

struct SourceNames {
  ErrorSource source;
  const char* name;
  const char* title;
};
constexpr SourceNames kNames[] = {{ErrorSource::kGloveNoise, "glove_noise", "glove noise"},
                                  {ErrorSource::kHeldPoses, "held_poses", "held-pose error"},
                                  {ErrorSource::kBoneLengths, "bone_lengths", "bone lengths"},
                                  {ErrorSource::kBandOffset, "band_offset_and_slip", "band offset and slip"},
                                  {ErrorSource::kTracking, "tracking", "tracking"},
                                  {ErrorSource::kLag, "lag", "lag"}};

const SourceNames& namesOf(ErrorSource source) {
  return *std::find_if(std::begin(kNames), std::end(kNames),
                       [source](const SourceNames& names) { return names.source == source; });
}

}  // namespace

const char* errorSourceName(ErrorSource source) { return namesOf(source).name; }

const char* errorSourceTitle(ErrorSource source) { return namesOf(source).title; }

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
    exploration.close();
    const explore::ExplorationSummary summary = explore::summarize(exploration);
    runs.push_back({off, summary.simulation ? summary.simulation->truth.rms_m : 0.0, summary.points});
  }
  return runs;
}

}  // namespace hx::sim
