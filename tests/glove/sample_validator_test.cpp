// SPDX-License-Identifier: MIT
#include "glove/sample_validator.h"

#include <gtest/gtest.h>

#include "glove/simulated_glove.h"
#include "glove_test_support.h"

namespace hx::glove {
namespace {

using testing::defaultHand;

struct Stream {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGlove glove{profile, defaultHand().model, {}};
  SampleValidator validator{profile, defaultHand().model};
  int index = 0;
  GloveSample next() {
    // A hand slowly closing and opening, sampled at 100 Hz.
    const double phase = 0.5 - 0.5 * std::cos(index * 0.02);
    const hand::JointVector theta = phase * defaultHand().model.configuration("fist");
    return {Timestamp::fromSeconds(index++ * 0.01), glove.read(theta), {}};
  }
  int sensor(const std::string& name) const { return *profile.findSensor(name); }
};

TEST(SampleValidator, ACleanStreamHasNoFaults) {
  Stream stream;
  for (int i = 0; i < 1000; ++i) EXPECT_TRUE(stream.validator.validate(stream.next()).allValid()) << i;
  EXPECT_EQ(stream.validator.counts().samples_with_faults, 0);
}

TEST(SampleValidator, NanInvalidatesItsJointAndTheFingertipsOnThatChain) {
  Stream stream;
  stream.validator.validate(stream.next());
  GloveSample sample = stream.next();
  sample.raw[stream.sensor("index_pip")] = std::nan("");
  const ValidatedSample result = stream.validator.validate(sample);
  EXPECT_EQ(result.sensor_faults[stream.sensor("index_pip")], SensorFault::kNotANumber);
  EXPECT_FALSE(result.joint_valid[*defaultHand().model.findJoint("index_pip")]);
  EXPECT_FALSE(result.fingertip_valid[static_cast<int>(hand::Finger::kIndex)]);
  EXPECT_TRUE(result.fingertip_valid[static_cast<int>(hand::Finger::kMiddle)]);
  EXPECT_EQ(stream.validator.counts().not_a_number, 1);
}

TEST(SampleValidator, AWristFaultInvalidatesEveryFingertip) {
  Stream stream;
  GloveSample sample = stream.next();
  sample.raw[stream.sensor("wrist_flexion")] = 300.0;
  const ValidatedSample result = stream.validator.validate(sample);
  EXPECT_EQ(result.sensor_faults[stream.sensor("wrist_flexion")], SensorFault::kOutOfRange);
  for (bool valid : result.fingertip_valid) EXPECT_FALSE(valid);
}

TEST(SampleValidator, AnImpossibleJumpIsFlaggedAndTheNextGoodSampleIsNot) {
  Stream stream;
  for (int i = 0; i < 10; ++i) stream.validator.validate(stream.next());
  GloveSample spike = stream.next();
  const int s = stream.sensor("middle_mcp");
  spike.raw[s] = spike.raw[s] > 128 ? 0.0 : 255.0;
  EXPECT_EQ(stream.validator.validate(spike).sensor_faults[s], SensorFault::kJump);
  EXPECT_EQ(stream.validator.validate(stream.next()).sensor_faults[s], SensorFault::kNone);
}

TEST(SampleValidator, ASensorFrozenWhileTheHandMovesIsStuck) {
  Stream stream;
  const int s = stream.sensor("ring_pip");
  GloveSample first = stream.next();
  const double frozen = first.raw[s];
  stream.validator.validate(first);
  bool flagged = false;
  for (int i = 0; i < 400; ++i) {
    GloveSample sample = stream.next();
    sample.raw[s] = frozen;
    const ValidatedSample result = stream.validator.validate(sample);
    if (result.sensor_faults[s] == SensorFault::kStuck) {
      flagged = true;
      EXPECT_GE(sample.time.seconds(), 2.0) << "flagged before the stuck window passed";
      break;
    }
  }
  EXPECT_TRUE(flagged);
}

TEST(SampleValidator, AStillHandIsNotStuck) {
  Stream stream;
  const hand::JointVector flat = defaultHand().model.configuration("flat");
  SimulatedGloveOptions options;
  options.sensors.noise_raw = 0.0;
  SimulatedGlove quiet(stream.profile, defaultHand().model, options);
  for (int i = 0; i < 500; ++i) {
    const ValidatedSample result =
        stream.validator.validate({Timestamp::fromSeconds(i * 0.01), quiet.read(flat), {}});
    EXPECT_TRUE(result.allValid()) << i;
  }
}

TEST(SampleValidator, RejectsAWrongSensorCount) {
  Stream stream;
  EXPECT_THROW(stream.validator.validate({Timestamp(), Eigen::VectorXd::Zero(22), {}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace hx::glove
