// SPDX-License-Identifier: MIT
#include "glove/glove_profile.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "glove_test_support.h"
#include "support/replaced_text.h"
#include "support/temporary_directory.h"

namespace hx::glove {
namespace {

using testing::defaultHand;

TEST(GloveProfile, TheShippedProfilesHaveTheirSensorCounts) {
  EXPECT_EQ(testing::profile("paper-23").sensorCount(), 23);
  EXPECT_EQ(testing::profile("cyberglove-22").sensorCount(), 22);
  EXPECT_EQ(testing::profile("cyberglove-18").sensorCount(), 18);
}

TEST(GloveProfile, EveryModelJointGetsItsAngleFromSomewhere) {
  for (const char* name : {"paper-23", "cyberglove-22", "cyberglove-18"}) {
    const GloveProfile& profile = testing::profile(name);
    ASSERT_EQ(profile.jointSources().size(), 26u) << name;
    int sensed = 0;
    for (int j = 0; j < 26; ++j) sensed += profile.jointSources()[j].kind == JointSource::Kind::kSensor;
    EXPECT_EQ(sensed, profile.sensorCount()) << name << ": every sensor drives exactly one joint";
  }
}

TEST(GloveProfile, The18SensorGloveDrivesDipFromPip) {
  const GloveProfile& profile = testing::profile("cyberglove-18");
  const int dip = *defaultHand().model.findJoint("index_dip");
  const int pip = *defaultHand().model.findJoint("index_pip");
  EXPECT_EQ(profile.jointSources()[dip].kind, JointSource::Kind::kFollows);
  EXPECT_EQ(profile.jointSources()[dip].followed_joint, pip);
  EXPECT_EQ(profile.sensorsOfJoint(dip), profile.sensorsOfJoint(pip));
}

TEST(GloveProfile, ThePapersGloveLeavesTheThirdThumbCmcDofUnsensed) {
  const GloveProfile& profile = testing::profile("paper-23");
  const int rotation = *defaultHand().model.findJoint("thumb_cmc_rotation");
  EXPECT_EQ(profile.jointSources()[rotation].kind, JointSource::Kind::kFollows);
  EXPECT_TRUE(profile.switchChannels()[static_cast<int>(hand::Finger::kIndex)].has_value());
}

class ProfileFile : public ::testing::Test {
 protected:
  std::string messageFor(const std::string& text) {
    const hx::testing::TemporaryDirectory folder;
    const auto file = folder / "profile.yaml";
    writeFileAtomically(file, text);
    try {
      readGloveProfile(file, defaultHand().model);
    } catch (const FileError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string shipped_ = readFile(testing::shippedProfile("cyberglove-22"));
  std::string replaced(const std::string& from, const std::string& to) {
    return hx::testing::replacedText(shipped_, from, to);
  }
};

TEST_F(ProfileFile, AnUnknownSensorIsNamedWithItsLine) {
  const std::string message =
      messageFor(replaced("index_pip: {sensor: index_pij}", "index_pip: {sensor: index_pjj}"));
  EXPECT_NE(message.find("joints.index_pip.sensor: names no sensor of this profile"), std::string::npos)
      << message;
  EXPECT_NE(message.find("profile.yaml:"), std::string::npos) << message;
}

TEST_F(ProfileFile, AMisspeltKeyIsNamedWithTheKeyMeant) {
  const std::string message = messageFor(replaced("sensor_count: 22", "sensor_cuont: 22"));
  EXPECT_NE(message.find("profile.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key 'sensor_cuont' (did you mean 'sensor_count'?)"), std::string::npos)
      << message;
}

TEST_F(ProfileFile, AMissingJointIsNamed) {
  const std::string message = messageFor(replaced("  thumb_ip: {sensor: thumb_ij}\n", ""));
  EXPECT_NE(message.find("missing the joint 'thumb_ip'"), std::string::npos) << message;
}

TEST_F(ProfileFile, AWrongSensorCountIsRejected) {
  const std::string message = messageFor(replaced("sensor_count: 22", "sensor_count: 23"));
  EXPECT_NE(message.find("expected 23 sensors, but the list has 22"), std::string::npos) << message;
}

TEST_F(ProfileFile, AFollowsCycleIsRejected) {
  std::string text =
      replaced("index_pip: {sensor: index_pij}", "index_pip: {follows: index_dip, ratio: 1.5}");
  const auto at = text.find("index_dip: {sensor: index_dij}");
  text.replace(at, std::string("index_dip: {sensor: index_dij}").size(),
               "index_dip: {follows: index_pip, ratio: 0.6}");
  const std::string message = messageFor(text);
  EXPECT_NE(message.find("follows a cycle"), std::string::npos) << message;
}

TEST_F(ProfileFile, AnInvertedRawRangeIsRejected) {
  const std::string message = messageFor(
      replaced("{name: thumb_ij, raw_min: 1, raw_max: 254}", "{name: thumb_ij, raw_min: 254, raw_max: 1}"));
  EXPECT_NE(message.find("expected raw_max > raw_min"), std::string::npos) << message;
}

}  // namespace
}  // namespace hx::glove
