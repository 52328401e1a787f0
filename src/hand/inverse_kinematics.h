// SPDX-License-Identifier: MIT
/// @file Fingertip inverse kinematics: one finger's joints turned so that its fingertip
/// reaches a point, within the joints' limits, mimic joints following their rules. The
/// simulated operator places its tracing finger with it, and retargeting (hand/retarget.h)
/// places every finger of a robot hand.
#pragma once

#include <vector>

#include "core/transform.h"
#include "hand/hand_model.h"

namespace hx::hand {

/// The independent joints between `finger`'s fingertip and the root, root first. Mimic joints
/// are left out: they follow the joints they mimic.
std::vector<int> fingerChainJoints(const HandModel& model, Finger finger);

/// `start` with `joints` turned by damped least squares so that `finger`'s fingertip reaches
/// `p_wrist_target` (wrist frame). For the first 8 of 20 iterations the joints are pulled
/// towards `start` (0.02 m per radian of departure), which picks one of a redundant finger's
/// many solutions; then the pull lets go (1e-4), so that the fingertip lands on the target
/// instead of short of it. Every step is clamped to the joints' limits: a target out of reach
/// ends as near as the limits allow.
JointVector reachFingertip(const HandModel& model, Finger finger, const Vector3& p_wrist_target,
                           const JointVector& start, const std::vector<int>& joints);

}  // namespace hx::hand
