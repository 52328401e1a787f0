// SPDX-License-Identifier: MIT
// Whole shipped sessions, minutes long: what only their length shows. scripts/test leaves them
// out of the sanitizer build (label whole-sessions).
#include <gtest/gtest.h>

#include <algorithm>

#include "core/data_paths.h"
#include "explore/exploration_summary.h"
#include "sim/simulated_exploration.h"

namespace hx::sim {
namespace {

// Over the grid's whole two minutes the band creeps on the wrist after the calibration by
// touch measured where it sat, so the contacts' errors grow; their covariances must grow with
// them, and their 95 % ellipsoids still hold 90 to 98 % of the true errors (counted as
// SimulatedExploration.EachContactsCovarianceHoldsItsTrueErrorAsOftenAsItClaims counts).
TEST(WholeSession, TheGridsContactsClaimTheirErrorsHonestlyToItsEnd) {
  const Scenario scenario = readScenario(modelFile("scenarios/grid.yaml"));
  SimulatedExploration exploration(scenario, Method::kBest, 1);
  while (exploration.step()) {
  }
  exploration.close();
  const std::optional<explore::CovarianceHonesty> honesty =
      explore::summarize(exploration).simulation->contact_covariance;
  ASSERT_TRUE(honesty);
  EXPECT_GT(honesty->measured, 10000);
  EXPECT_GE(honesty->inside_95, 0.90) << "the covariances claim too little";
  EXPECT_LE(honesty->inside_95, 0.98) << "the covariances claim too much";
}

// The mug's whole minute, as `hx explore --scenario mug` runs it: its decomposition finds the
// body, the handle and the hollow inside. Seeds 1 and 4 took it apart into two overlapping
// bodies (F-score 0.74 and 0.73) when the hollow was fitted from its lining's own axes.
TEST(WholeSession, TheMugsContactsMakeABodyAHandleAndAHollow) {
  const Scenario scenario = readScenario(modelFile("scenarios/mug.yaml"));
  for (const std::uint64_t seed : {1, 4}) {
    SimulatedExploration exploration(scenario, Method::kBest, seed);
    while (exploration.step()) {
    }
    exploration.close();
    const explore::ExplorationSummary summary = explore::summarize(exploration);
    ASSERT_TRUE(summary.shape) << summary.shape_error;
    const std::vector<shape::Primitive>& primitives = summary.shape->primitives;
    const auto hollows = std::count_if(primitives.begin(), primitives.end(),
                                       [](const shape::Primitive& p) { return p.cavity; });
    EXPECT_EQ(hollows, 1) << "seed " << seed;
    EXPECT_GE(primitives.size() - hollows, 2U) << "seed " << seed << ": a body and a handle";
    EXPECT_GE(summary.simulation->shape->f_score_5mm, 0.85) << "seed " << seed;
  }
}

}  // namespace
}  // namespace hx::sim
