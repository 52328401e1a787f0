// SPDX-License-Identifier: MIT
/// @file A human hand's motion mapped onto a robot hand: the robot's palm held where the
/// human's is (the rigid motion that best puts its knuckles and flat fingertips on theirs),
/// and each of its fingers turned by inverse kinematics so that its fingertip reaches the
/// human's, within its limits and mimics.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/transform.h"
#include "hand/hand_model.h"

namespace hx::hand {

struct RetargetedPose {
  Transform3 T_world_wrist = Transform3::Identity();  ///< the robot's
  JointVector theta;                                  ///< the robot's joints, mimics applied
  /// Per finger: how far the robot's fingertip is from the human's, in metres; NaN for a
  /// finger the robot does not have.
  std::array<double, kFingerCount> error_m{};
  /// Per finger: one of its joints ended at a limit (where the error is more than the
  /// solver's, the human's fingertip is out of the robot's reach).
  std::array<bool, kFingerCount> at_limit{};
};

class Retargeter {
 public:
  /// Both models must outlive the retargeter. Joints that two fingers share (a palm or a
  /// wrist joint) stay where the robot's "flat" configuration has them: each finger's
  /// inverse kinematics turns its own joints only.
  Retargeter(const HandModel& human, const HandModel& robot);

  /// The robot's pose for the human's wrist pose and joint angles. Each call starts from the
  /// last one's solution, so that a motion maps to a smooth motion. With a `lead` finger the
  /// robot has, its wrist then moves by what that fingertip still misses, as an arm would: the
  /// lead fingertip lands on the human's wherever the palm fit and the limits left it (a hand
  /// shaped unlike the human's), and the others keep their place relative to it.
  RetargetedPose map(const Transform3& T_world_wrist_human, const JointVector& theta_human,
                     std::optional<Finger> lead = std::nullopt);

  /// Where the robot's wrist frame is in the human's ("robot" and "human" for their wrists).
  const Transform3& T_human_robot() const { return T_human_robot_; }

 private:
  const HandModel& human_;
  const HandModel& robot_;
  Transform3 T_human_robot_;
  std::array<std::vector<int>, kFingerCount> own_joints_;
  JointVector last_;
};

}  // namespace hx::hand
