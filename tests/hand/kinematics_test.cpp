// SPDX-License-Identifier: MIT
#include "hand/kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "core/units.h"
#include "hand/human_hand.h"
#include "hand/inverse_kinematics.h"

namespace hx::hand {
namespace {

JointVector randomTheta(const HandModel& model, std::mt19937& rng) {
  JointVector theta(model.dof());
  for (int j = 0; j < model.dof(); ++j) {
    std::uniform_real_distribution<double> within(model.joints()[j].lower_rad, model.joints()[j].upper_rad);
    theta[j] = within(rng);
  }
  return theta;
}

TEST(ForwardKinematics, EveryFramePoseIsRigid) {
  const HumanHand hand = makeHumanHand();
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    for (const Transform3& T : forwardKinematics(hand.model, randomTheta(hand.model, rng))) {
      EXPECT_TRUE(isRotation(T.linear(), 1e-9));
    }
  }
}

TEST(ForwardKinematics, JointsKeepSegmentLengths) {
  // A joint rotates its frame about its own origin, so the distance between a frame and its
  // parent never changes with theta.
  const HumanHand hand = makeHumanHand();
  const auto T_flat = forwardKinematics(hand.model, hand.model.configuration("flat"));
  std::mt19937 rng(4);
  const auto T_any = forwardKinematics(hand.model, randomTheta(hand.model, rng));
  for (std::size_t i = 1; i < hand.model.frames().size(); ++i) {
    const int parent = hand.model.frames()[i].parent;
    const double flat = (T_flat[i].translation() - T_flat[parent].translation()).norm();
    const double any = (T_any[i].translation() - T_any[parent].translation()).norm();
    EXPECT_NEAR(flat, any, 1e-12) << hand.model.frames()[i].name;
  }
}

TEST(ForwardKinematics, FlexingTheIndexDipMovesOnlyTheIndexTipAboutTheDipAxis) {
  const HumanHand hand = makeHumanHand();
  JointVector theta = hand.model.configuration("flat");
  const auto before = fingertipPoses(hand.model, theta);
  const int dip = *hand.model.findJoint("index_dip");
  theta[dip] = degToRad(30.0);
  const auto after = fingertipPoses(hand.model, theta);
  for (Finger finger : kAllFingers) {
    const int f = static_cast<int>(finger);
    if (finger == Finger::kIndex) {
      EXPECT_NEAR(rotationDistance(before[f], after[f]), degToRad(30.0), 1e-12);
      // The tip moves towards the palm (-z in the wrist frame).
      EXPECT_LT(after[f].translation().z(), before[f].translation().z());
    } else {
      EXPECT_TRUE(before[f].isApprox(after[f], 1e-15)) << fingerName(finger);
    }
  }
}

TEST(ForwardKinematics, WorldPosesChainTheBandAndTheWristOffset) {
  const HumanHand hand = makeHumanHand();
  std::mt19937 rng(5);
  const JointVector theta = randomTheta(hand.model, rng);
  const Transform3 T_world_band =
      makeTransform(Quaternion(0.9, 0.1, -0.3, 0.2).normalized(), Vector3(0.3, -0.1, 0.2));
  const Transform3 T_band_wrist =
      makeTransform(Quaternion(Eigen::AngleAxisd(0.2, Vector3::UnitX())), Vector3(0.05, 0, 0));
  const auto T_wrist_tips = fingertipPoses(hand.model, theta);
  const auto T_world_tips = fingertipPosesInWorld(hand.model, theta, T_world_band, T_band_wrist);
  for (int f = 0; f < kFingerCount; ++f) {
    EXPECT_TRUE(T_world_tips[f].isApprox(T_world_band * T_band_wrist * T_wrist_tips[f], 1e-12));
  }
}

TEST(ForwardKinematics, RejectsAWrongLengthOrANonFiniteAngle) {
  const HumanHand hand = makeHumanHand();
  try {
    forwardKinematics(hand.model, JointVector::Zero(25));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "hx::hand::forwardKinematics(): expected 26 joint angles, got 25");
  }
  JointVector theta = JointVector::Zero(26);
  theta[*hand.model.findJoint("ring_pip")] = std::nan("");
  try {
    forwardKinematics(hand.model, theta);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'ring_pip'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hx::hand

namespace hx::hand {
namespace {

// A pad faces across its last segment, square to that joint's axis, and to the palm's side:
// curling the finger moves its tip the way its pad faces.
TEST(Kinematics, AFingersPadFacesAcrossItsLastSegmentToThePalmsSide) {
  const HumanHand hand = makeHumanHand();
  const HandModel& model = hand.model;
  for (const char* configuration : {"flat", "point", "fist"}) {
    const JointVector theta = model.configuration(configuration);
    const std::vector<Transform3> T_wrist_frames = forwardKinematics(model, theta);
    for (Finger finger : kAllFingers) {
      const Vector3 pad = padDirection(model, theta, finger);
      ASSERT_NEAR(pad.norm(), 1.0, 1e-9) << configuration << " " << fingerName(finger);
      // The frame that turns with the finger's last joint: its axis and its origin.
      const int last_joint = fingerChainJoints(model, finger).back();
      int frame = -1;
      for (int i = 0; i < static_cast<int>(model.frames().size()); ++i)
        if (model.frames()[static_cast<std::size_t>(i)].joint == last_joint) frame = i;
      ASSERT_GE(frame, 0);
      const Vector3 axis =
          T_wrist_frames[static_cast<std::size_t>(frame)].linear() * model.joints()[last_joint].axis;
      const Vector3 lever = fingertipPoses(model, theta)[static_cast<int>(finger)].translation() -
                            T_wrist_frames[static_cast<std::size_t>(frame)].translation();
      EXPECT_LT(std::abs(pad.dot(axis)), 1e-6) << configuration << " " << fingerName(finger);
      EXPECT_LT(std::abs(pad.dot(lever.normalized())), 1e-6) << configuration << " " << fingerName(finger);
    }
    if (std::string(configuration) == "flat") {
      const auto flat = fingertipPoses(model, theta);
      const auto fist = fingertipPoses(model, model.configuration("fist"));
      for (Finger finger : {Finger::kIndex, Finger::kMiddle, Finger::kRing, Finger::kLittle}) {
        const int f = static_cast<int>(finger);
        EXPECT_GT(padDirection(model, theta, finger)
                      .dot((fist[f].translation() - flat[f].translation()).normalized()),
                  0.3)
            << fingerName(finger);
      }
    }
  }
}

}  // namespace
}  // namespace hx::hand
