// SPDX-License-Identifier: MIT
// The simulated operator around a solid: each stroke's finger is on the stroke while it
// presses, its switch alone is pressed, the hand stays outside the object between strokes,
// and a session on the mug gets contacts from every finger.
#include "sim/operator.h"

#include <gtest/gtest.h>

#include <iostream>
#include <map>

#include "core/data_paths.h"
#include "core/units.h"
#include "explore/exploration_summary.h"
#include "hand/human_hand.h"
#include "hand/kinematics.h"
#include "hand/person.h"
#include "sim/simulated_exploration.h"

namespace hx::sim {
namespace {

Scenario mugFor(double duration_s) {
  Scenario scenario = readScenario(modelFile("scenarios/mug.yaml"));
  scenario.duration_s = duration_s;
  return scenario;
}

TEST(SimulatedOperator, EachStrokesFingerPressesOnItAndTheHandGoesAroundTheObject) {
  // 50 s of the shipped 60: at a faster pace the wrist, a moment behind the fingertip, falls
  // too far behind it on the handle's short strokes.
  const Scenario scenario = mugFor(50.0);
  ASSERT_TRUE(scenario.around_object);
  ASSERT_EQ(scenario.fingers.size(), 5u);
  // A person of their own bones: the inverse kinematics puts their fingertip on the stroke.
  const hand::HumanHand model = hand::makeHumanHand(scenario.hand);
  const hand::Person person(scenario.person, model.model, hand::defaultT_band_wrist(), scenario.seed);
  ASSERT_GT(person.boneScaleRms_pct(), 2.0);
  const SimulatedOperator simulated(scenario, person.hand());
  Vector3 low = Vector3::Constant(1.0), high = Vector3::Constant(-1.0);
  for (const Vector3& v : scenario.surface.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  std::map<hand::Finger, int> pressed;
  double worst_tip_m = 0.0;
  for (int step = 0; step < 5000; ++step) {
    const OperatorState state = simulated.at(Timestamp::fromSeconds(0.01 * step));
    int pressing = 0;
    for (double force : state.force_N) pressing += force > 0.0 ? 1 : 0;
    EXPECT_LE(pressing, 1);
    // The wrist never enters the object's bounding box, not even between strokes.
    const Vector3 wrist = state.T_world_wrist.translation();
    EXPECT_FALSE(((wrist.array() > low.array()) && (wrist.array() < high.array())).all())
        << 0.01 * step << " s";
    if (!state.in_contact) continue;
    ++pressed[state.finger];
    EXPECT_GT(state.force_N[static_cast<int>(state.finger)], 0.0);
    const Vector3 tip =
        state.T_world_wrist *
        hand::fingertipPoses(person.hand(), state.theta)[static_cast<int>(state.finger)].translation();
    worst_tip_m = std::max(worst_tip_m, (tip - state.target_world).norm());
  }
  EXPECT_LT(mToMm(worst_tip_m), 1.0);
  for (hand::Finger finger : hand::kAllFingers) EXPECT_GT(pressed[finger], 100) << hand::fingerName(finger);
}

// What the issue asks of a five-finger session: every finger contributes contacts.
TEST(SimulatedOperator, AFiveFingerSessionOnTheMugGetsContactsFromEveryFinger) {
  // With the model's own hand, every finger's contacts are within the pipeline's own error.
  // (50 s of the shipped 60: rings outside, lines across the top, strokes over the handle and
  // rings inside, each finger tracing a share.)
  Scenario scenario = mugFor(50.0);
  scenario.person = hand::PersonSpec::ideal();
  SimulatedExploration exploration(scenario, Method::kBest);
  while (exploration.step()) {
  }
  std::map<hand::Finger, int> contacts;
  for (const explore::ContactPoint& contact : exploration.session().contacts()) ++contacts[contact.finger];
  for (hand::Finger finger : hand::kAllFingers) {
    EXPECT_GT(contacts[finger], 50) << hand::fingerName(finger);
    std::cout << hand::fingerName(finger) << ": " << contacts[finger] << " contacts\n";
  }
  const explore::ExplorationSummary summary = explore::summarize(exploration);
  ASSERT_TRUE(summary.simulation);
  EXPECT_LT(mToMm(summary.simulation->truth.rms_m), 12.0);
  ASSERT_TRUE(summary.shape) << summary.shape_error;
}

}  // namespace
}  // namespace hx::sim
