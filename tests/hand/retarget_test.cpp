// SPDX-License-Identifier: MIT
// Fingertip inverse kinematics and retargeting: a robot mapped onto itself follows itself
// exactly; a target out of reach ends at a limit, nearer than it started; the human's
// pointing index lands on the robot's.
#include "hand/retarget.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/data_paths.h"
#include "hand/human_hand.h"
#include "hand/inverse_kinematics.h"
#include "hand/kinematics.h"
#include "hand/urdf_hand.h"

namespace hx::hand {
namespace {

HandModel shippedRobot() {
  const std::filesystem::path file = modelFile("hands/five-finger-robot.urdf");
  return readUrdfHand(file, readUrdfTips(tipsSidecarPathFor(file)));
}

// Joint angles drawn uniformly from the middle 80 % of every independent joint's range,
// mimics following: bent, as fingers that touch are (a straight finger is singular: its
// fingertip cannot move along it).
JointVector randomWithinLimits(const HandModel& model, std::mt19937_64& rng) {
  JointVector theta(model.dof());
  for (int j = 0; j < model.dof(); ++j) {
    const Joint& joint = model.joints()[j];
    const double margin = 0.1 * (joint.upper_rad - joint.lower_rad);
    theta[j] =
        std::uniform_real_distribution<double>(joint.lower_rad + margin, joint.upper_rad - margin)(rng);
  }
  return model.withMimics(theta);
}

TEST(InverseKinematics, AFingersChainIsItsIndependentJointsRootFirst) {
  const HandModel robot = shippedRobot();
  std::vector<std::string> names;
  for (int j : fingerChainJoints(robot, Finger::kIndex)) names.push_back(robot.joints()[j].name);
  EXPECT_EQ(names, (std::vector<std::string>{"ff_j4", "ff_j3", "ff_j2"})) << "ff_j1 mimics ff_j2";
}

TEST(InverseKinematics, ATargetOutOfReachEndsAtALimitNearerThanItStarted) {
  const HandModel robot = shippedRobot();
  const JointVector start = robot.clampToLimits(robot.configuration("flat"));
  const Vector3 p_tip = fingertipPoses(robot, start)[1].translation();
  const Vector3 beyond = p_tip + 0.05 * p_tip.normalized();  // 5 cm further out than a straight finger
  const std::vector<int> chain = fingerChainJoints(robot, Finger::kIndex);
  const JointVector reached = reachFingertip(robot, Finger::kIndex, beyond, start, chain);
  const double error_m = (fingertipPoses(robot, reached)[1].translation() - beyond).norm();
  EXPECT_LE(error_m, (p_tip - beyond).norm() + 1e-9);
  EXPECT_GT(error_m, 0.04);
  for (int j = 0; j < robot.dof(); ++j) {
    EXPECT_GE(reached[j], robot.joints()[j].lower_rad - 1e-12);
    EXPECT_LE(reached[j], robot.joints()[j].upper_rad + 1e-12);
  }
}

// The robot retargeted onto itself, along a smooth motion through random bent
// configurations: the landmarks coincide, so the wrist stays put, and every fingertip that
// no limit holds back follows to within 10 micrometres.
TEST(Retarget, ARobotMappedOntoItselfFollowsItself) {
  const HandModel robot = shippedRobot();
  Retargeter retargeter(robot, robot);
  EXPECT_LT((retargeter.T_human_robot().matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-9);
  std::mt19937_64 rng(5);
  JointVector from = randomWithinLimits(robot, rng);
  for (int i = 0; i < 10; ++i) retargeter.map(Transform3::Identity(), from);  // settled from the flat start
  double worst_m = 0.0;
  int finger_frames = 0, held_by_limits = 0;
  for (int leg = 0; leg < 6; ++leg) {
    const JointVector to = randomWithinLimits(robot, rng);
    for (int step = 1; step <= 40; ++step) {
      const JointVector theta = robot.withMimics(from + (to - from) * (step / 40.0));
      const RetargetedPose pose = retargeter.map(Transform3::Identity(), theta);
      for (int f = 0; f < kFingerCount; ++f) {
        ++finger_frames;
        if (pose.at_limit[f]) {
          ++held_by_limits;
        } else {
          worst_m = std::max(worst_m, pose.error_m[f]);
        }
      }
    }
    from = to;
  }
  EXPECT_LT(worst_m, 1e-5);
  // The thumb and the little finger have five joints for three coordinates: their solution
  // may wander into a limit, which says so.
  EXPECT_LT(held_by_limits, finger_frames / 20);
}

// The human model pointing: the robot's index fingertip lands on theirs, and its wrist is
// where the best fit of the two flat hands puts it.
TEST(Retarget, TheHumansPointingIndexLandsOnTheRobots) {
  const HumanHand human = makeHumanHand();
  const HandModel robot = shippedRobot();
  Retargeter retargeter(human.model, robot);
  Transform3 T_world_wrist = Transform3::Identity();
  T_world_wrist.translation() = Vector3(0.1, -0.2, 0.3);
  const JointVector point = human.model.configuration("point");
  RetargetedPose pose;
  for (int i = 0; i < 5; ++i) pose = retargeter.map(T_world_wrist, point);  // settled from the flat start
  EXPECT_LT(pose.error_m[static_cast<int>(Finger::kIndex)], 1e-4);
  const Vector3 human_tip = T_world_wrist * fingertipPoses(human.model, point)[1].translation();
  const Vector3 robot_tip = pose.T_world_wrist * fingertipPoses(robot, pose.theta)[1].translation();
  EXPECT_LT((human_tip - robot_tip).norm(), 1e-4);
  for (int j = 0; j < robot.dof(); ++j) {
    EXPECT_GE(pose.theta[j], robot.joints()[j].lower_rad - 1e-12) << robot.joints()[j].name;
    EXPECT_LE(pose.theta[j], robot.joints()[j].upper_rad + 1e-12) << robot.joints()[j].name;
  }
}

// The same robot told it has no little finger (a four-finger hand, as Allegro's): its palm is
// fitted to the four fingers it has, the index still lands, and the little finger has no error.
TEST(Retarget, AHandWithoutALittleFingerIsMappedOnTheFingersItHas) {
  const HumanHand human = makeHumanHand();
  const std::filesystem::path file = modelFile("hands/five-finger-robot.urdf");
  std::array<std::string, kFingerCount> tips = readUrdfTips(tipsSidecarPathFor(file));
  tips[static_cast<int>(Finger::kLittle)].clear();
  const HandModel four = readUrdfHand(file, tips);
  Retargeter retargeter(human.model, four);
  const Retargeter five(human.model, shippedRobot());
  EXPECT_GT((retargeter.T_human_robot().matrix() - five.T_human_robot().matrix()).norm(), 1e-4)
      << "the palm is fitted to the four fingers alone";
  const JointVector point = human.model.configuration("point");
  RetargetedPose pose;
  for (int i = 0; i < 5; ++i) pose = retargeter.map(Transform3::Identity(), point);
  EXPECT_LT(pose.error_m[static_cast<int>(Finger::kIndex)], 1e-4);
  EXPECT_TRUE(std::isnan(pose.error_m[static_cast<int>(Finger::kLittle)]));
  EXPECT_FALSE(pose.at_limit[static_cast<int>(Finger::kLittle)]);
  for (Finger finger : four.fingers()) EXPECT_TRUE(std::isfinite(pose.error_m[static_cast<int>(finger)]));
}

// A robot hand two thirds the size of the human's cannot reach their pointing fingertip with
// its palm where theirs is; led by its index, its wrist moves until it does, and the others
// keep their place relative to it.
TEST(Retarget, ALeadFingerBringsTheWristToWhereItsFingertipLands) {
  const HumanHand human = makeHumanHand();
  const HandModel full = shippedRobot();
  const HandModel small = withBoneScales(full, std::vector<double>(full.frames().size(), 0.66));
  const JointVector point = human.model.configuration("point");
  Retargeter held(human.model, small), led(human.model, small);
  RetargetedPose palm, index;
  for (int i = 0; i < 5; ++i) {
    palm = held.map(Transform3::Identity(), point);
    index = led.map(Transform3::Identity(), point, Finger::kIndex);
  }
  const int f = static_cast<int>(Finger::kIndex);
  EXPECT_GT(palm.error_m[f], 0.01) << "out of reach with the palm held";
  EXPECT_LT(index.error_m[f], 1e-9);
  const Vector3 human_tip = fingertipPoses(human.model, point)[f].translation();
  const Vector3 robot_tip = index.T_world_wrist * fingertipPoses(small, index.theta)[f].translation();
  EXPECT_LT((human_tip - robot_tip).norm(), 1e-9);
  EXPECT_TRUE(isRotation(index.T_world_wrist.linear(), 1e-9));
  EXPECT_LT((index.T_world_wrist.linear() - palm.T_world_wrist.linear()).norm(), 1e-12)
      << "the wrist moves, it does not turn";
}

}  // namespace
}  // namespace hx::hand
