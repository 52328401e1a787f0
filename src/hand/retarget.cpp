// SPDX-License-Identifier: MIT
#include "hand/retarget.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>

#include "hand/inverse_kinematics.h"
#include "hand/kinematics.h"

namespace hx::hand {

namespace {

// The knuckle and fingertip of each of `fingers`, with the hand flat, as the columns of a
// 3 x 2n matrix. The knuckle is the third joint from the fingertip: a finger's MCP (below its
// PIP and DIP), the thumb's base (below its IP and MCP), in a human's hand and in a robot's.
Eigen::Matrix3Xd flatLandmarks(const HandModel& model, const std::vector<Finger>& fingers) {
  const std::vector<Transform3> frames =
      forwardKinematics(model, model.clampToLimits(model.configuration("flat")));
  Eigen::Matrix3Xd points(3, 2 * static_cast<Eigen::Index>(fingers.size()));
  for (std::size_t f = 0; f < fingers.size(); ++f) {
    const Finger finger = fingers[f];
    int knuckle = model.fingertipFrame(finger), joints_below = 0;
    for (int frame = knuckle; frame >= 0 && joints_below < 3; frame = model.frames()[frame].parent) {
      if (model.frames()[frame].joint < 0) continue;
      knuckle = frame;
      ++joints_below;
    }
    points.col(2 * f) = frames[knuckle].translation();
    points.col(2 * f + 1) = frames[model.fingertipFrame(finger)].translation();
  }
  return points;
}

}  // namespace

Retargeter::Retargeter(const HandModel& human, const HandModel& robot)
    : human_(human), robot_(robot), last_(robot.clampToLimits(robot.configuration("flat"))) {
  // The robot's palm where the human's is: the rigid motion that best puts its knuckles and
  // flat fingertips on theirs, for the fingers the robot has.
  T_human_robot_.matrix() =
      Eigen::umeyama(flatLandmarks(robot, robot.fingers()), flatLandmarks(human, robot.fingers()), false);
  std::array<std::vector<int>, kFingerCount> chains;
  std::vector<int> uses(static_cast<std::size_t>(robot.dof()), 0);
  for (Finger finger : robot.fingers()) {
    chains[static_cast<int>(finger)] = fingerChainJoints(robot, finger);
    for (int j : chains[static_cast<int>(finger)]) ++uses[static_cast<std::size_t>(j)];
  }
  for (Finger finger : robot.fingers()) {
    for (int j : chains[static_cast<int>(finger)]) {
      if (uses[static_cast<std::size_t>(j)] == 1) own_joints_[static_cast<int>(finger)].push_back(j);
    }
  }
}

RetargetedPose Retargeter::map(const Transform3& T_world_wrist_human, const JointVector& theta_human,
                               std::optional<Finger> lead) {
  const auto human_tips = fingertipPoses(human_, theta_human);
  const Transform3 T_robot_human = T_human_robot_.inverse();
  JointVector theta = last_;
  for (Finger finger : kAllFingers) {
    const int f = static_cast<int>(finger);
    if (own_joints_[f].empty()) continue;
    theta =
        reachFingertip(robot_, finger, T_robot_human * human_tips[f].translation(), theta, own_joints_[f]);
  }
  RetargetedPose pose;
  pose.theta = robot_.withMimics(theta);
  const auto robot_tips = fingertipPoses(robot_, pose.theta);
  // The wrist's shift that puts the lead fingertip on the human's, in the robot's wrist frame.
  Vector3 shift = Vector3::Zero();
  if (lead && robot_.hasFinger(*lead)) {
    const int f = static_cast<int>(*lead);
    shift = T_robot_human * human_tips[f].translation() - robot_tips[f].translation();
  }
  pose.T_world_wrist = T_world_wrist_human * T_human_robot_ * Eigen::Translation3d(shift);
  pose.error_m.fill(std::numeric_limits<double>::quiet_NaN());
  for (Finger finger : robot_.fingers()) {
    const int f = static_cast<int>(finger);
    pose.error_m[f] =
        (robot_tips[f].translation() + shift - T_robot_human * human_tips[f].translation()).norm();
    for (int j : own_joints_[f]) {
      const Joint& joint = robot_.joints()[j];
      if (theta[j] <= joint.lower_rad + 1e-9 || theta[j] >= joint.upper_rad - 1e-9) pose.at_limit[f] = true;
    }
  }
  last_ = theta;
  return pose;
}

}  // namespace hx::hand
