// SPDX-License-Identifier: MIT
// The exploration targets on the shipped scenarios, through the whole simulated pipeline:
// the best method's error against the true geometry is at most half the paper method's.
#include <gtest/gtest.h>

#include <string>

#include "core/data_paths.h"
#include "core/units.h"
#include "explore/exploration_summary.h"
#include "sim/simulated_exploration.h"

namespace hx::sim {
namespace {

explore::ExplorationSummary explore(const std::string& name, Method method, std::uint64_t seed,
                                    double seconds = 0.0) {
  Scenario scenario = readScenario(modelFile("scenarios/" + name + ".yaml"));
  if (seconds > 0.0) scenario.duration_s = seconds;
  SimulatedExploration exploration(scenario, method, seed);
  while (exploration.step()) {
  }
  return explore::summarize(exploration);
}

class EveryScenario : public testing::TestWithParam<const char*> {};

// A part of each scenario (the first 16 s: every stroke kind of each shape) with both methods.
TEST_P(EveryScenario, TheBestMethodHalvesThePaperMethodsErrorAgainstTheTruth) {
  const explore::ExplorationSummary paper = explore(GetParam(), Method::kPaper, 1, 16.0);
  const explore::ExplorationSummary best = explore(GetParam(), Method::kBest, 1, 16.0);
  ASSERT_GT(paper.points, 50u);
  ASSERT_GT(best.points, 50u);
  const double paper_rms = mToMm(paper.simulation->truth.rms_m);
  const double best_rms = mToMm(best.simulation->truth.rms_m);
  EXPECT_LE(best_rms, 0.5 * paper_rms) << "paper " << paper_rms << " mm, best " << best_rms << " mm";
  EXPECT_LT(best_rms, 12.0);
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryScenario, testing::Values("circle", "triangle", "grid", "box"));

}  // namespace
}  // namespace hx::sim
