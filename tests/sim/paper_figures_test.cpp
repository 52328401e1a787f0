// SPDX-License-Identifier: MIT
// The exploration targets on the shipped scenarios, through the whole simulated pipeline:
// the paper method with the paper's noise profile gives about the paper's figures. Full
// sessions over several seeds: the optimised build runs these, the sanitizer build does not.
#include <gtest/gtest.h>

#include <string>

#include "core/data_paths.h"
#include "core/units.h"
#include "explore/exploration_summary.h"
#include "sim/simulated_exploration.h"

namespace hx::sim {
namespace {

explore::ExplorationSummary explore(const std::string& name, Method method, std::uint64_t seed) {
  const Scenario scenario = readScenario(modelFile("scenarios/" + name + ".yaml"));
  SimulatedExploration exploration(scenario, method, seed);
  while (exploration.step()) {
  }
  return explore::summarize(exploration);
}

struct PaperFigures {
  const char* scenario;
  double points;
  double sigma_mm;
  int seeds;
};

class ThePapersFigures : public testing::TestWithParam<PaperFigures> {};

// The paper's figures come from one session each; ours scatter from seed to seed (each seed a
// person of their own, docs/scenarios.md) as much as people's sessions would (circle: 3 to
// 8 mm), so the targets hold for the mean over seeds: eight for the 40 s sessions, four for
// the 2 minute grid. The points within 2.5 %, the plane's sigma within 25 %.
TEST_P(ThePapersFigures, ThePaperMethodAndProfileGiveTheirPointsAndSigma) {
  const PaperFigures& figures = GetParam();
  const int seeds = figures.seeds;
  double points = 0.0, sigma_mm = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const explore::ExplorationSummary summary = explore(figures.scenario, Method::kPaper, seed);
    points += static_cast<double>(summary.points) / seeds;
    sigma_mm += mToMm(summary.plane.sigma_m) / seeds;
  }
  EXPECT_NEAR(points, figures.points, 0.025 * figures.points);
  EXPECT_NEAR(sigma_mm, figures.sigma_mm, 0.25 * figures.sigma_mm);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ThePapersFigures,
                         testing::Values(PaperFigures{"circle", 245, 5.37, 8},
                                         PaperFigures{"triangle", 259, 6.02, 8},
                                         PaperFigures{"grid", 1387, 5.86, 4}),
                         [](const testing::TestParamInfo<PaperFigures>& test) {
                           return std::string(test.param.scenario);
                         });

}  // namespace
}  // namespace hx::sim
