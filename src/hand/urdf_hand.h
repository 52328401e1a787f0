// SPDX-License-Identifier: MIT
/// @file Hand models as URDF, the robot description that ROS, MoveIt and robot simulators read:
/// any HandModel written as URDF, and a URDF hand read into a HandModel with urdfdom.
#pragma once

#include <array>
#include <filesystem>
#include <string>

#include "hand/hand_model.h"

namespace hx::hand {

/// The model as URDF text: a link per frame, and a joint per frame below the root, revolute
/// with its axis, limits and mimic rule for a joint frame and fixed otherwise. Joints keep their names;
/// a fixed frame's joint is named after its link. The fingertip links are named in a comment.
std::string handModelUrdf(const HandModel& model, const std::string& robot_name);

/// Reads a URDF hand: its revolute, continuous and fixed joints become the model's frames,
/// parents before children, joints in that order; a mimic joint follows its joint. `tip_links` names the
/// fingertip links, thumb first. The configurations are "flat" (every joint at 0, clamped to its limits) and
/// "fist" (every joint at its upper limit).
/// @throws FileError naming the file for what urdfdom cannot parse, a prismatic, planar or
///   floating joint, a mimic of no other revolute joint, or a fingertip link that is not there;
///   std::invalid_argument for a mimic of a mimic joint (HandModel).
HandModel readUrdfHand(const std::filesystem::path& file,
                       const std::array<std::string, kFingerCount>& tip_links);

}  // namespace hx::hand
