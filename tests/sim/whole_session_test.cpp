// SPDX-License-Identifier: MIT
// Whole shipped sessions, minutes long: what only their length shows. scripts/test leaves them
// out of the sanitizer build (label whole-sessions).
#include <gtest/gtest.h>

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
  const std::optional<explore::CovarianceHonesty> honesty =
      explore::summarize(exploration).simulation->contact_covariance;
  ASSERT_TRUE(honesty);
  EXPECT_GT(honesty->measured, 10000);
  EXPECT_GE(honesty->inside_95, 0.90) << "the covariances claim too little";
  EXPECT_LE(honesty->inside_95, 0.98) << "the covariances claim too much";
}

}  // namespace
}  // namespace hx::sim
