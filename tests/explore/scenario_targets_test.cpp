// SPDX-License-Identifier: MIT
// The exploration targets on the shipped scenarios, through the whole simulated pipeline:
// the best method's error against the true geometry is at most half the paper method's.
#include <gtest/gtest.h>

#include <string>

#include "core/data_paths.h"
#include "explore/simulated_exploration.h"

namespace hx::explore {
namespace {

nlohmann::ordered_json explore(const std::string& name, Method method, std::uint64_t seed, double seconds = 0.0) {
  sim::Scenario scenario = sim::readScenario(modelFile("scenarios/" + name + ".yaml"));
  if (seconds > 0.0) scenario.duration_s = seconds;
  SimulatedExploration exploration(scenario, method, seed);
  while (exploration.step()) {
  }
  return exploration.report();
}

class EveryScenario : public testing::TestWithParam<const char*> {};

// A part of each scenario (the first 16 s: every stroke kind of each shape) with both methods.
TEST_P(EveryScenario, TheBestMethodHalvesThePaperMethodsErrorAgainstTheTruth) {
  const nlohmann::ordered_json paper = explore(GetParam(), Method::kPaper, 1, 16.0);
  const nlohmann::ordered_json best = explore(GetParam(), Method::kBest, 1, 16.0);
  ASSERT_GT(paper["points"].get<int>(), 50);
  ASSERT_GT(best["points"].get<int>(), 50);
  const double paper_rms = paper["truth"]["rms_mm"].get<double>();
  const double best_rms = best["truth"]["rms_mm"].get<double>();
  EXPECT_LE(best_rms, 0.5 * paper_rms) << "paper " << paper_rms << " mm, best " << best_rms << " mm";
  EXPECT_LT(best_rms, 12.0);
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryScenario, testing::Values("circle", "triangle", "grid", "box"));

}  // namespace
}  // namespace hx::explore
