// SPDX-License-Identifier: MIT
/// @file The hand as an Open Inventor graph: written from a HumanHand, read back into a
/// HandModel, and posed by joint angles for display.
///
/// The graph is a tree of SoSeparator/SoTransform nodes with the wrist as root. Every named
/// SoTransform is a frame of the kinematic tree; its translation is the link vector in its
/// parent's frame and its rotation the frame's rest orientation. A joint frame rotates on top
/// of that rest orientation about the axis given in the sidecar (hand_sidecar.h). Display
/// geometry sits in unnamed Separators and does not move frames.
#pragma once

#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoTransform.h>

#include <filesystem>
#include <vector>

#include "hand/hand_model.h"
#include "hand/hand_sidecar.h"
#include "hand/human_hand.h"
#include "inventor/node_ref.h"

namespace hx::inventor {

/// The graph of `hand` in its zero configuration, with display geometry.
NodeRef<SoSeparator> makeHandGraph(const hand::HumanHand& hand);

/// Writes `hand` as `inventor_file` plus its sidecar (hand::sidecarPathFor()).
/// @throws hx::FileError when a file cannot be written.
void writeHandModel(const hand::HumanHand& hand, const std::filesystem::path& inventor_file);

/// The kinematic model of a hand graph and its sidecar. `name` names the graph's file in
/// errors. @throws hx::FileError when the graph and the sidecar disagree, a joint frame has
/// a scale or a centre, or a frame sits below a non-rigid transformation.
hand::HandModel handModelFromGraph(SoNode* root, const hand::HandSidecar& sidecar,
                                   const std::filesystem::path& name);

/// A hand model read from an Inventor file and its sidecar, with the graph for display.
struct LoadedHand {
  hand::HandModel model;
  NodeRef<SoSeparator> graph;
  std::string rest_pose;  ///< the configuration shown while nothing drives the hand
};
/// @throws hx::FileError as readInventorFile(), readHandSidecar() and handModelFromGraph().
LoadedHand loadHandModel(const std::filesystem::path& inventor_file);

/// The one door to the kinematic hand of sessions and glove calibrations. Sessions use the
/// human hand of the operator's size (hand::makeHumanHand() of the scenario's or the live
/// setup's dimensions); a model file (`hx glove calibrate --model`, written by `hx hand scale`)
/// names that size in its sidecar, and its frames must be those of the hand of that size, so
/// that a calibration made with it fits the sessions of that hand. Empty: the shipped hand.
/// @throws hx::FileError naming the file when it cannot be read, names no size, or is not the
///         human hand of its size (naming the fingertip furthest off, and by how much).
hand::HumanHand openSessionHand(const std::filesystem::path& inventor_file);

/// The fingertip sensor's mark: a small blue ball.
SoSeparator* makeFingertipMark(double radius_m);

/// Poses a hand graph: sets each joint's SoTransform rotation to rest * R(axis, theta), a
/// mimic joint by its rule.
class HandPoser {
 public:
  /// Finds the joint frames' nodes of `model` in `graph`, the Transforms named after the
  /// frames (coinName()), searched in this graph only, since Coin's name dictionary is global.
  /// @throws std::invalid_argument when a joint node is missing.
  HandPoser(SoNode* graph, const hand::HandModel& model);
  /// @throws std::invalid_argument when theta has the wrong size.
  void setJointAngles(const hand::JointVector& theta);

 private:
  hand::HandModel model_;
  std::vector<NodeRef<SoTransform>> joint_nodes_;
  std::vector<Quaternion> rest_rotations_;
  std::vector<Vector3> axes_;
};

/// The transform of an SbMatrix, as Coin computes it for nodes (row-vector convention).
Transform3 toTransform(const class SbMatrix& matrix);

}  // namespace hx::inventor
