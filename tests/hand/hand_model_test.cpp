// SPDX-License-Identifier: MIT
#include "hand/hand_model.h"

#include <gtest/gtest.h>

namespace hx::hand {
namespace {

std::array<int, kFingerCount> allTipsAt(int frame) { return {frame, frame, frame, frame, frame}; }

TEST(HandModel, RejectsAParentAfterItsChild) {
  std::vector<Frame> frames{{"root", -1, Transform3::Identity(), -1},
                            {"a", 2, Transform3::Identity(), -1},
                            {"b", 0, Transform3::Identity(), -1}};
  EXPECT_THROW(HandModel(frames, {}, allTipsAt(0), {}), std::invalid_argument);
}

TEST(HandModel, RejectsAJointThatDrivesNoFrame) {
  std::vector<Frame> frames{{"root", -1, Transform3::Identity(), -1}};
  std::vector<Joint> joints{{"lonely", Vector3::UnitY(), -1.0, 1.0}};
  try {
    HandModel(frames, joints, allTipsAt(0), {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "hx::hand::HandModel(): joint 'lonely' drives no frame");
  }
}

TEST(HandModel, RejectsANonUnitAxisAndInvertedLimits) {
  std::vector<Frame> frames{{"root", -1, Transform3::Identity(), -1}, {"j", 0, Transform3::Identity(), 0}};
  EXPECT_THROW(HandModel(frames, {{"j", Vector3(0, 2, 0), -1, 1}}, allTipsAt(1), {}), std::invalid_argument);
  EXPECT_THROW(HandModel(frames, {{"j", Vector3::UnitY(), 1, -1}}, allTipsAt(1), {}), std::invalid_argument);
}

TEST(HandModel, RejectsAConfigurationOfTheWrongLength) {
  std::vector<Frame> frames{{"root", -1, Transform3::Identity(), -1}, {"j", 0, Transform3::Identity(), 0}};
  std::vector<Joint> joints{{"j", Vector3::UnitY(), -1, 1}};
  try {
    HandModel(frames, joints, allTipsAt(1), {{"fist", JointVector::Zero(3)}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "hx::hand::HandModel(): configuration 'fist': expected 1 joint angles, got 3");
  }
}

TEST(HandModel, FindsFramesAndJointsByName) {
  std::vector<Frame> frames{{"root", -1, Transform3::Identity(), -1}, {"j", 0, Transform3::Identity(), 0}};
  const HandModel model(frames, {{"j", Vector3::UnitY(), -1, 1}}, allTipsAt(1),
                        {{"flat", JointVector::Zero(1)}});
  EXPECT_EQ(model.findFrame("j"), 1);
  EXPECT_EQ(model.findJoint("j"), 0);
  EXPECT_EQ(model.frameOfJoint(0), 1);
  EXPECT_FALSE(model.findFrame("nope").has_value());
  EXPECT_THROW(model.configuration("fist"), std::invalid_argument);
  EXPECT_DOUBLE_EQ(model.clampToLimits(JointVector::Constant(1, 5.0))[0], 1.0);
}

TEST(Finger, NamesRoundTrip) {
  for (Finger finger : kAllFingers) EXPECT_EQ(fingerFromName(fingerName(finger)), finger);
  EXPECT_THROW(fingerFromName("pinky"), std::invalid_argument);
}

}  // namespace
}  // namespace hx::hand
