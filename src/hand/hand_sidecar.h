// SPDX-License-Identifier: MIT
/// @file The joint data that sits beside a hand's Inventor file (`hand.iv` ->
/// `hand.joints.yaml`): joint axes and limits, the fingertip sensor frames and the named
/// reference configurations. The Inventor file holds the frames and the display geometry;
/// an Inventor rotation of angle zero has no axis, so the axes live here.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hand/hand_model.h"
#include "hand/human_hand.h"

namespace hx::hand {

struct HandSidecar {
  std::string root_frame = "wrist";
  std::vector<Joint> joints;  ///< in the order of the joint vector
  std::array<std::string, kFingerCount> fingertip_frames;
  /// Configuration name -> joint name -> angle (radians); joints not listed are zero.
  std::map<std::string, std::map<std::string, double>> configurations;
  std::optional<HandDimensions> dimensions;
  /// The configuration a display shows while nothing drives the hand.
  std::string rest_pose = "flat";
};

/// The sidecar file of an Inventor hand model: same folder, `<stem>.joints.yaml`.
std::filesystem::path sidecarPathFor(const std::filesystem::path& inventor_file);

/// Reads a sidecar. @throws hx::FileError naming the file, the line and what was expected.
HandSidecar readHandSidecar(const std::filesystem::path& file);

/// The sidecar of `model` as YAML text, referring to `inventor_file_name`.
std::string sidecarText(const HandModel& model, const std::optional<HandDimensions>& dimensions,
                        const std::string& rest_pose, const std::string& inventor_file_name);

/// Full joint vectors from a sidecar's configurations.
/// @throws std::invalid_argument when a configuration names a joint that is not in `joints`.
std::map<std::string, JointVector> configurationVectors(const HandSidecar& sidecar);

}  // namespace hx::hand
