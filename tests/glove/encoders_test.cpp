// SPDX-License-Identifier: MIT
// A robot hand's encoders as a joint source: exact to their step, mimic joints following,
// recordings by joint name read like a glove's and validated like one, except that a joint
// held still is no stuck sensor.
#include "glove/encoders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "core/units.h"
#include "glove/csv_glove.h"
#include "glove/glove_protocols.h"
#include "glove/sample_validator.h"
#include "hand/kinematics.h"
#include "hand/urdf_hand.h"
#include "support/temporary_directory.h"
#include "support/udp_datagram.h"

namespace hx::glove {
namespace {

const hand::HandModel& robotHand() {
  static const hand::HandModel model = [] {
    const std::filesystem::path file = modelFile("hands/five-finger-robot.urdf");
    return hand::readUrdfHand(file, hand::readUrdfTips(hand::tipsSidecarPathFor(file)));
  }();
  return model;
}

hand::JointVector randomTheta(const hand::HandModel& model, std::mt19937& rng) {
  hand::JointVector theta(model.dof());
  for (int j = 0; j < model.dof(); ++j) {
    const hand::Joint& joint = model.joints()[j];
    theta[j] = std::uniform_real_distribution<double>(joint.lower_rad, joint.upper_rad)(rng);
  }
  return model.withMimics(theta);
}

TEST(Encoders, ReadTheJointsToTheirStepAndTheMimicJointsFollow) {
  const hand::HandModel& model = robotHand();
  const GloveProfile profile = encoderProfile(model, "five-finger-robot");
  EXPECT_EQ(profile.sensorCount(), 18) << "one channel per independent joint";
  EXPECT_EQ(profile.kind(), SensorKind::kEncoders);
  EXPECT_EQ(profile.switchChannels()[1], "index_contact");
  const GloveCalibration calibration = encoderCalibration(profile);
  std::mt19937 rng(3);
  double worst_joint_deg = 0.0, worst_tip_m = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const hand::JointVector theta = randomTheta(model, rng);
    const Eigen::VectorXd readings = encoderReadings(profile, model, theta, 0.1);
    for (Eigen::Index s = 0; s < readings.size(); ++s) {
      EXPECT_NEAR(readings[s] * 10.0, std::round(readings[s] * 10.0), 1e-9) << "a whole number of steps";
    }
    const hand::JointVector measured = calibration.jointAngles(readings);
    worst_joint_deg = std::max(worst_joint_deg, radToDeg((measured - theta).cwiseAbs().maxCoeff()));
    const auto true_tips = hand::fingertipPoses(model, theta);
    const auto measured_tips = hand::fingertipPoses(model, measured);
    for (int f = 0; f < hand::kFingerCount; ++f)
      worst_tip_m =
          std::max(worst_tip_m, (measured_tips[f].translation() - true_tips[f].translation()).norm());
  }
  // Half a step per joint, and a mimic joint copies its master's error.
  EXPECT_LE(worst_joint_deg, 0.05 + 1e-9);
  // Four joints of half a step over lever arms below 0.13 m: well under half a millimetre.
  EXPECT_LT(worst_tip_m, 0.4e-3);
  EXPECT_GT(worst_tip_m, 0.0) << "the step is felt";
}

TEST(Encoders, ARecordingByJointNameIsReadAndValidatedLikeAGlove) {
  const hand::HandModel& model = robotHand();
  const GloveProfile profile = encoderProfile(model, "five-finger-robot");
  const hx::testing::TemporaryDirectory folder;
  std::string header = "time_s";
  for (const SensorSpec& channel : profile.sensors()) header += "," + channel.name;
  header += ",index_contact\n";
  // 4 s with every joint still but the index's middle joint bending; the last row sets one
  // joint past its limit and loses another.
  std::string rows;
  for (int i = 0; i <= 400; ++i) {
    rows += std::to_string(i * 0.01);
    for (const SensorSpec& channel : profile.sensors()) {
      double deg = 0.0;
      if (channel.name == "ff_j2") deg = 10.0 + 0.1 * i;
      if (i == 400 && channel.name == "ff_j3") deg = 120.0;  // the limit is 90
      rows += "," + (i == 400 && channel.name == "mf_j3" ? std::string("nan") : std::to_string(deg));
    }
    rows += i > 200 ? ",1\n" : ",0\n";
  }
  writeFileAtomically(folder / "encoders.csv", header + rows);
  CsvGloveSource source(folder / "encoders.csv", profile);
  SampleValidator validator(profile, model);
  const GloveCalibration calibration = encoderCalibration(profile);
  int samples = 0;
  ValidatedSample last;
  hand::JointVector theta;
  while (const auto sample = source.next(Duration::zero())) {
    last = validator.validate(*sample);
    theta = calibration.jointAngles(sample->raw);
    ++samples;
    if (samples == 300) {
      EXPECT_TRUE(last.allValid()) << "joints held still for 3 s are no stuck sensors";
      EXPECT_NEAR(radToDeg(theta[*model.findJoint("ff_j1")]), radToDeg(theta[*model.findJoint("ff_j2")]),
                  1e-9);
      EXPECT_EQ(sample->contact[1], true);
    }
  }
  EXPECT_EQ(samples, 401);
  EXPECT_EQ(validator.counts().stuck, 0);
  EXPECT_EQ(validator.counts().out_of_range, 1);
  EXPECT_EQ(validator.counts().not_a_number, 1);
  EXPECT_EQ(validator.counts().jump, 0);
  EXPECT_FALSE(last.fingertip_valid[1]) << "the index past its limit";
  EXPECT_FALSE(last.fingertip_valid[2]) << "the middle finger without its reading";
  EXPECT_TRUE(last.fingertip_valid[3]);

  // A column that names no joint of this hand: the file, the line, and the name.
  writeFileAtomically(folder / "other.csv", "time_s,ff_j9\n0,1\n");
  try {
    CsvGloveSource other(folder / "other.csv", profile);
    FAIL() << "no error";
  } catch (const FileError& error) {
    EXPECT_NE(std::string(error.what()).find("other.csv:1"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("ff_j9"), std::string::npos) << error.what();
  }
}

// Encoders streaming over UDP name their joints: in any order, a joint left out reads NaN,
// and a line naming no joint of this hand is dropped and said.
TEST(Encoders, AsciiLinesByJointNameOverUdp) {
  const hand::HandModel& model = robotHand();
  const GloveProfile profile = encoderProfile(model, "five-finger-robot");
  const int port = 48000 + static_cast<int>(::getpid() % 1000);
  SessionClock clock;
  LiveGloveSource source(profile, openUdpPort(parseUdpEndpoint("udp:" + std::to_string(port))),
                         LiveProtocol::kAscii, clock);
  ASSERT_TRUE(hx::testing::sendUdpDatagram(port, "ff_j3=31.5 ff_j9=2\nth_j1=12.5,ff_j3=31.5 S2\n"));
  std::optional<GloveSample> sample;
  for (int i = 0; i < 20 && !sample; ++i) sample = source.next(std::chrono::milliseconds(50));
  ASSERT_TRUE(sample.has_value());
  EXPECT_EQ(sample->raw[*profile.findSensor("ff_j3")], 31.5);
  EXPECT_EQ(sample->raw[*profile.findSensor("th_j1")], 12.5);
  EXPECT_TRUE(std::isnan(sample->raw[*profile.findSensor("mf_j3")]));
  EXPECT_TRUE(sample->contact[static_cast<int>(hand::Finger::kIndex)].value_or(false));
  EXPECT_EQ(source.counters().malformed, 1);
  EXPECT_NE(source.counters().last_problem.find("'ff_j9' is no joint of this hand"), std::string::npos)
      << source.counters().last_problem;
}

// A robot's contacts as efforts against a threshold: in a recording's `<finger>_effort` column
// and by name in a line; a missing effort says nothing, and a switch channel takes 0 or 1 only.
TEST(Encoders, EffortsAtOrAboveTheThresholdAreContacts) {
  const hand::HandModel& model = robotHand();
  const GloveProfile efforts = encoderProfile(model, "five-finger-robot", 0.1, 0.5);
  EXPECT_EQ(efforts.switchChannels()[1], "index_effort");
  const hx::testing::TemporaryDirectory folder;
  std::string header = "time_s", zeros;
  for (const SensorSpec& channel : efforts.sensors()) {
    header += "," + channel.name;
    zeros += ",0";
  }
  writeFileAtomically(folder / "efforts.csv", header + ",index_effort\n0" + zeros + ",0.2\n0.01" + zeros +
                                                  ",0.5\n0.02" + zeros + ",\n");
  CsvGloveSource source(folder / "efforts.csv", efforts);
  EXPECT_EQ(source.next(Duration::zero())->contact[1], false);
  EXPECT_EQ(source.next(Duration::zero())->contact[1], true);
  EXPECT_FALSE(source.next(Duration::zero())->contact[1].has_value()) << "no effort read, no contact known";

  const auto parse = [](const GloveProfile& profile, const std::string& line) {
    const std::unique_ptr<RecordParser> parser =
        makeAsciiLineParser(profile.sensorCount(), {profile.sensors()[0].name}, profile.switchChannels(),
                            profile.contactThreshold());
    std::vector<GloveRecord> records;
    parser->feed(std::vector<std::uint8_t>(line.begin(), line.end()), records);
    return std::pair{records, parser->lastProblem()};
  };
  const std::string joint = efforts.sensors()[0].name;
  const auto [touching, none] = parse(efforts, joint + "=10 index_effort=0.9 thumb_effort=0.1\n");
  ASSERT_EQ(touching.size(), 1u) << none;
  EXPECT_EQ(touching[0].contacts[1], true);
  EXPECT_EQ(touching[0].contacts[0], false);
  EXPECT_FALSE(touching[0].contacts[2].has_value());
  EXPECT_NE(parse(efforts, joint + "=10 index_effort=high\n").second.find("'index_effort' is no number"),
            std::string::npos);
  const GloveProfile switches = encoderProfile(model, "five-finger-robot");
  EXPECT_EQ(parse(switches, joint + "=10 index_contact=1\n").first.at(0).contacts[1], true);
  EXPECT_NE(parse(switches, joint + "=10 index_contact=0.7\n").second.find("no switch state 0 or 1"),
            std::string::npos);
}

}  // namespace
}  // namespace hx::glove
