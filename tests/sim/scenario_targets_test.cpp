// SPDX-License-Identifier: MIT
// The exploration targets on the shipped scenarios, through the whole simulated pipeline:
// with the model's own hand, the best method's error against the true geometry is at most
// half the paper method's; a realistic person, whom the held-pose calibration cannot see,
// costs it most of its accuracy, and calibration by touch takes most of that away again.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "core/data_paths.h"
#include "core/units.h"
#include "explore/exploration_summary.h"
#include "sim/simulated_exploration.h"

namespace hx::sim {
namespace {

using CalibrationMethod = Scenario::Calibration::Method;

explore::ExplorationSummary explore(const std::string& name, Method method, std::uint64_t seed,
                                    double seconds, const std::optional<hand::PersonSpec>& person,
                                    CalibrationMethod calibration = CalibrationMethod::kTouch) {
  Scenario scenario = readScenario(modelFile("scenarios/" + name + ".yaml"));
  scenario.duration_s = seconds;
  scenario.calibration.method = calibration;
  if (person) scenario.person = *person;
  SimulatedExploration exploration(scenario, method, seed);
  while (exploration.step()) {
  }
  exploration.close();
  return explore::summarize(exploration);
}

class EveryScenario : public testing::TestWithParam<const char*> {};

// A part of each scenario (the first 16 s: every stroke kind of each shape) with both methods.
TEST_P(EveryScenario, TheBestMethodHalvesThePaperMethodsErrorAgainstTheTruth) {
  const hand::PersonSpec ideal = hand::PersonSpec::ideal();
  const explore::ExplorationSummary paper = explore(GetParam(), Method::kPaper, 1, 16.0, ideal);
  const explore::ExplorationSummary best = explore(GetParam(), Method::kBest, 1, 16.0, ideal);
  ASSERT_GT(paper.points, 50u);
  ASSERT_GT(best.points, 50u);
  const double paper_rms = mToMm(paper.simulation->truth.rms_m);
  const double best_rms = mToMm(best.simulation->truth.rms_m);
  EXPECT_LE(best_rms, 0.5 * paper_rms) << "paper " << paper_rms << " mm, best " << best_rms << " mm";
  EXPECT_LT(best_rms, 12.0);
}

// The shipped scenario's own person against the model's hand: the same session, seed for
// seed, only the person differs. The error grows by more than the person's band offset
// would move a point on its own, since their bones bend every contact differently.
TEST(RealisticPerson, CostsTheHeldPoseCalibrationMoreThanTheirBandOffset) {
  const explore::ExplorationSummary ideal =
      explore("grid", Method::kBest, 2, 16.0, hand::PersonSpec::ideal(), CalibrationMethod::kPoses);
  const explore::ExplorationSummary person =
      explore("grid", Method::kBest, 2, 16.0, std::nullopt, CalibrationMethod::kPoses);
  ASSERT_TRUE(ideal.simulation && person.simulation);
  EXPECT_EQ(ideal.simulation->person.band_offset_mm, 0.0);
  const double offset_mm = person.simulation->person.band_offset_mm;
  EXPECT_GT(offset_mm, 1.0);
  const double ideal_mm = mToMm(ideal.simulation->truth.rms_m);
  const double person_mm = mToMm(person.simulation->truth.rms_m);
  EXPECT_GT(person_mm, std::hypot(ideal_mm, offset_mm))
      << "ideal " << ideal_mm << " mm, person " << person_mm;
  // The tracker and the glove are as good either way: the error is the person's.
  EXPECT_NEAR(*person.simulation->position_rms_mm, *ideal.simulation->position_rms_mm, 1.0);
  EXPECT_NEAR(*person.simulation->joint_rms_deg, *ideal.simulation->joint_rms_deg, 1.0);
}

// The same person, calibrated by touch as well: the touches see their bones and their band.
TEST(RealisticPerson, CalibrationByTouchTakesMostOfTheirErrorAway) {
  const explore::ExplorationSummary poses =
      explore("grid", Method::kBest, 2, 16.0, std::nullopt, CalibrationMethod::kPoses);
  const explore::ExplorationSummary touch = explore("grid", Method::kBest, 2, 16.0, std::nullopt);
  ASSERT_TRUE(poses.simulation && touch.simulation);
  EXPECT_FALSE(poses.touch_calibration);
  ASSERT_TRUE(touch.touch_calibration);
  EXPECT_GE(touch.touch_calibration->touches, 50);
  EXPECT_LT(touch.touch_calibration->heldout_residual_mm, 4.0);
  const double poses_mm = mToMm(poses.simulation->truth.rms_m);
  const double touch_mm = mToMm(touch.simulation->truth.rms_m);
  EXPECT_LT(touch_mm, 0.4 * poses_mm) << "held poses " << poses_mm << " mm, touch " << touch_mm << " mm";
  EXPECT_LT(touch_mm, 4.0);
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryScenario, testing::Values("circle", "triangle", "grid", "box"));

}  // namespace
}  // namespace hx::sim
