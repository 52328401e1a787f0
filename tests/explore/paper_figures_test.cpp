// SPDX-License-Identifier: MIT
// The exploration targets on the shipped scenarios, through the whole simulated pipeline:
// the paper method with the paper's noise profile gives about the paper's figures. Full
// sessions over several seeds: the optimised build runs these, the sanitizer build does not.
#include <gtest/gtest.h>

#include <string>

#include "core/data_paths.h"
#include "explore/simulated_exploration.h"

namespace hx::explore {
namespace {

nlohmann::ordered_json explore(const std::string& name, Method method, std::uint64_t seed) {
  const sim::Scenario scenario = sim::readScenario(modelFile("scenarios/" + name + ".yaml"));
  SimulatedExploration exploration(scenario, method, seed);
  while (exploration.step()) {
  }
  return exploration.report();
}

struct PaperFigures {
  const char* scenario;
  double points;
  double sigma_mm;
  int seeds;
};

class ThePapersFigures : public testing::TestWithParam<PaperFigures> {};

// The paper's figures come from one session each; ours scatter from seed to seed as much as a
// person's sessions would (circle: 3 to 10 mm), so the target holds for the mean over seeds:
// eight for the 40 s sessions, four for the 2 minute grid.
TEST_P(ThePapersFigures, ThePaperMethodAndProfileGiveThemWithinAQuarter) {
  const PaperFigures& figures = GetParam();
  const int seeds = figures.seeds;
  double points = 0.0, sigma_mm = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const nlohmann::ordered_json report = explore(figures.scenario, Method::kPaper, seed);
    points += report["points"].get<double>() / seeds;
    sigma_mm += report["plane"]["sigma_mm"].get<double>() / seeds;
  }
  EXPECT_NEAR(points, figures.points, 0.25 * figures.points);
  EXPECT_NEAR(sigma_mm, figures.sigma_mm, 0.25 * figures.sigma_mm);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ThePapersFigures,
                         testing::Values(PaperFigures{"circle", 245, 5.37, 8}, PaperFigures{"triangle", 259, 6.02, 8},
                                         PaperFigures{"grid", 1387, 5.86, 4}),
                         [](const testing::TestParamInfo<PaperFigures>& test) { return std::string(test.param.scenario); });

}  // namespace
}  // namespace hx::explore
