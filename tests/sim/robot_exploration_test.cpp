// SPDX-License-Identifier: MIT
// A robot hand explores through the same pipeline as a person: its arm puts the pointing
// fingertip on the strokes, its encoders read its joints to 0.1 degrees, and its wrist pose
// comes from the band on its wrist or from the arm itself.
#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/units.h"
#include "explore/exploration_summary.h"
#include "hand/kinematics.h"
#include "hand/urdf_hand.h"
#include "sim/operator.h"
#include "sim/simulated_exploration.h"
#include "support/temporary_directory.h"

namespace hx::sim {
namespace {

Scenario robotCircle(const std::string& wrist, double duration_s) {
  std::string text = readFile(modelFile("scenarios/robot-circle.yaml"));
  const std::string band_line = "wrist: band ";
  text.replace(text.find(band_line), band_line.size(), "wrist: " + wrist + " ");
  Scenario scenario = parseScenario(text, "robot-circle.yaml");
  scenario.duration_s = duration_s;
  return scenario;
}

TEST(RobotOperator, TheArmPutsThePointingFingertipOnTheStrokeAndKeepsTheOthersCurled) {
  const Scenario scenario = robotCircle("given", 40.0);
  ASSERT_TRUE(scenario.robot);
  const std::filesystem::path urdf = modelFile("hands/five-finger-robot.urdf");
  const hand::HandModel robot = hand::readUrdfHand(urdf, hand::readUrdfTips(hand::tipsSidecarPathFor(urdf)));
  const SimulatedOperator arm(scenario, robot, OperatorBody::kRobot);
  int pressed = 0;
  double worst_m = 0.0;
  for (int step = 0; step < 4000; ++step) {
    const OperatorState state = arm.at(Timestamp::fromSeconds(0.01 * step));
    const auto tips = hand::fingertipPoses(robot, state.theta);
    // The other fingers stay clear of the table: only the pointing one reaches down to it.
    for (hand::Finger finger : hand::kAllFingers) {
      if (finger == hand::Finger::kIndex) continue;
      EXPECT_GT((state.T_world_wrist * tips[static_cast<int>(finger)].translation()).z(), 0.01)
          << hand::fingerName(finger) << " at " << 0.01 * step << " s";
    }
    if (!state.in_contact) continue;
    ++pressed;
    const Vector3 tip = state.T_world_wrist * tips[static_cast<int>(hand::Finger::kIndex)].translation();
    worst_m = std::max(worst_m, (tip - state.target_world).norm());
  }
  EXPECT_GT(pressed, 1500);
  EXPECT_LT(worst_m, 1e-6) << "an arm is where it is sent";
}

TEST(RobotExploration, WithTheWristGivenTheContactsAreWithinTheEncodersStep) {
  sim::SimulatedExploration exploration(robotCircle("given", 40.0), Method::kBest);
  while (exploration.step()) {
  }
  const explore::ExplorationSummary summary = explore::summarize(exploration);
  EXPECT_GT(summary.points, 1000u);
  ASSERT_TRUE(summary.simulation && summary.simulation->robot);
  EXPECT_EQ(summary.simulation->robot->wrist, "given");
  // Half a 0.1-degree step on each joint of the chain, over its lever arm.
  EXPECT_LT(mToMm(summary.simulation->truth.rms_m), 0.5);
}

TEST(RobotExploration, WithTheBandOnItsWristTheTrackerSetsTheError) {
  sim::SimulatedExploration exploration(robotCircle("band", 12.0), Method::kBest);
  while (exploration.step()) {
  }
  const explore::ExplorationSummary summary = explore::summarize(exploration);
  EXPECT_GT(summary.points, 150u);
  ASSERT_TRUE(summary.simulation && summary.simulation->position_rms_mm);
  EXPECT_LT(mToMm(summary.simulation->truth.rms_m), 3.0);
}

// Seed 3 draws a band mount 0.7 mm and 0.42 degrees from where the robot's drawing puts it:
// the mount as drawn leaves 2 mm, the mount calibrated from the arm's touches of the sheet's
// dots well under the 1.5 mm target.
TEST(RobotExploration, TheBandsMountCalibratedByTouchTakesOutTheMountsError) {
  const auto truthRms_mm = [](bool by_touch) {
    Scenario scenario = robotCircle("band", 12.0);
    scenario.robot->mount_by_touch = by_touch;
    sim::SimulatedExploration exploration(scenario, Method::kBest, 3);
    while (exploration.step()) {
    }
    const explore::ExplorationSummary summary = explore::summarize(exploration);
    EXPECT_EQ(summary.touch_calibration.has_value(), by_touch);
    return mToMm(summary.simulation->truth.rms_m);
  };
  const double drawn_mm = truthRms_mm(false), touched_mm = truthRms_mm(true);
  EXPECT_GT(drawn_mm, 1.5);
  EXPECT_LT(touched_mm, 1.0);
}

// The shipped hand told it has only a thumb, an index and a middle finger, its sidecar beside a
// copy of it: it explores the circle as the five-finger hand does, its encoders have no
// contact channel for the fingers it lacks, and a scenario that traces with one is refused.
TEST(RobotExploration, AHandOfThreeFingersExploresWithTheFingersItHas) {
  const hx::testing::TemporaryDirectory folder;
  const std::filesystem::path urdf = folder / "three-finger-robot.urdf";
  std::filesystem::copy_file(modelFile("hands/five-finger-robot.urdf"), urdf);
  writeFileAtomically(hand::tipsSidecarPathFor(urdf),
                      "fingertips: {thumb: th_tip, index: ff_tip, middle: mf_tip}\n");
  Scenario scenario = robotCircle("given", 12.0);
  scenario.robot->urdf = urdf;
  sim::SimulatedExploration exploration(scenario, Method::kBest);
  ASSERT_NE(exploration.robotHand(), nullptr);
  EXPECT_EQ(hand::missingFingersText(exploration.robotHand()->model), "ring, little");
  const auto& switches = exploration.calibration().profile().switchChannels();
  EXPECT_TRUE(switches[static_cast<int>(hand::Finger::kIndex)].has_value());
  EXPECT_FALSE(switches[static_cast<int>(hand::Finger::kRing)].has_value());
  while (exploration.step()) {
  }
  const explore::ExplorationSummary summary = explore::summarize(exploration);
  EXPECT_GT(summary.points, 250u);
  ASSERT_TRUE(summary.simulation);
  EXPECT_LT(mToMm(summary.simulation->truth.rms_m), 0.5);

  scenario.fingers = {hand::Finger::kRing};
  try {
    sim::SimulatedExploration refused(scenario, Method::kBest);
    FAIL() << "a hand without a ring finger traced with it";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the ring finger, which the hand has not"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hx::sim
