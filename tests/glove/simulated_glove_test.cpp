// SPDX-License-Identifier: MIT
#include "glove/simulated_glove.h"

#include <gtest/gtest.h>

#include "glove_test_support.h"

namespace hx::glove {
namespace {

using testing::defaultHand;

TEST(SimulatedGlove, IsReproducibleForASeed) {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGlove a(profile, defaultHand().model, {});
  SimulatedGlove b(profile, defaultHand().model, {});
  const hand::JointVector fist = defaultHand().model.configuration("fist");
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.read(fist), b.read(fist));
  SimulatedGloveOptions other;
  other.seed = 2;
  SimulatedGlove c(profile, defaultHand().model, other);
  EXPECT_NE(a.read(fist), c.read(fist));
}

TEST(SimulatedGlove, QuantisesToWholeUnitsWithinTheRawRange) {
  const GloveProfile& profile = testing::profile("cyberglove-22");
  SimulatedGlove glove(profile, defaultHand().model, {});
  hand::JointVector extreme =
      defaultHand().model.configuration("fist") * 3.0;  // beyond the limits: saturates
  const Eigen::VectorXd raw = glove.read(extreme);
  for (int s = 0; s < raw.size(); ++s) {
    EXPECT_EQ(raw[s], std::round(raw[s]));
    EXPECT_GE(raw[s], profile.sensors()[s].raw_min);
    EXPECT_LE(raw[s], profile.sensors()[s].raw_max);
  }
}

TEST(SimulatedGlove, AbductionSensorsReadTheNeighbouringFlexion) {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGlove glove(profile, defaultHand().model, {});
  const hand::JointVector flat = defaultHand().model.configuration("flat");
  hand::JointVector flexed = flat;
  flexed[*defaultHand().model.findJoint("middle_mcp_flexion")] = 1.2;
  const int abduction = *profile.findSensor("index_abduction");
  EXPECT_NE(glove.idealReading(flat)[abduction], glove.idealReading(flexed)[abduction]);
  SimulatedGloveOptions linear;
  linear.sensors = GloveSensorModel::exactlyLinear();
  SimulatedGlove uncoupled(profile, defaultHand().model, linear);
  EXPECT_EQ(uncoupled.idealReading(flat)[abduction], uncoupled.idealReading(flexed)[abduction]);
}

TEST(SimulatedGlove, SwitchesCloseAboveTheThresholdAndBounceBriefly) {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGloveOptions options;
  options.switches.threshold_N = 1.0;
  options.switches.bounce_s = 0.004;
  SimulatedGlove glove(profile, defaultHand().model, options);
  const hand::JointVector flat = defaultHand().model.configuration("flat");
  const int index = static_cast<int>(hand::Finger::kIndex);
  std::array<double, hand::kFingerCount> force{};
  int flips_while_pressed = 0;
  bool last = false;
  for (int i = 0; i < 200; ++i) {  // 1 kHz: the switch is pressed from 50 ms on
    force[index] = i >= 50 ? 2.0 : 0.0;
    const GloveSample sample = glove.sample(Timestamp::fromSeconds(i * 0.001), flat, force);
    ASSERT_TRUE(sample.contact[index].has_value());
    if (i < 50) {
      EXPECT_FALSE(*sample.contact[index]) << i;
    }
    if (i >= 55) {
      EXPECT_TRUE(*sample.contact[index]) << i;
    }
    if (i >= 50 && *sample.contact[index] != last) ++flips_while_pressed;
    last = *sample.contact[index];
  }
  EXPECT_GE(flips_while_pressed, 1);
}

}  // namespace
}  // namespace hx::glove
