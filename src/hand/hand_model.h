// SPDX-License-Identifier: MIT
/// @file The kinematic model of a hand: a tree of frames, some of them rotated by joints.
///
/// The model is immutable; the state is a joint vector `theta` (radians, one entry per
/// joint, in the model's joint order). Algorithms are free functions (kinematics.h). The
/// same model serves a human hand (loaded from an Inventor file and its sidecar) and a
/// robot hand (its joints read from encoders): nothing in it is specific to a glove.
#pragma once

#include <Eigen/Core>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/transform.h"

namespace hx::hand {

/// The five fingers, in the order of every per-finger array of the project.
enum class Finger { kThumb = 0, kIndex, kMiddle, kRing, kLittle };
inline constexpr int kFingerCount = 5;
inline constexpr std::array<Finger, kFingerCount> kAllFingers{Finger::kThumb, Finger::kIndex, Finger::kMiddle,
                                                              Finger::kRing, Finger::kLittle};
/// "thumb", "index", "middle", "ring", "little".
const char* fingerName(Finger finger);
/// The finger of that name.
/// @throws std::invalid_argument for any other name.
Finger fingerFromName(const std::string& name);

/// A joint coupled to another, as robot hands couple their distal joints: its angle is
/// `multiplier * theta[joint] + offset_rad`, whatever theta holds for it.
struct JointMimic {
  int joint = -1;  ///< the joint it follows, index into HandModel::joints()
  double multiplier = 1.0;
  double offset_rad = 0.0;
};

/// A revolute joint: a rotation by theta about `axis`, a unit vector in the joint frame.
struct Joint {
  std::string name;
  Vector3 axis = Vector3::UnitZ();
  double lower_rad = -3.14159265358979;
  double upper_rad = 3.14159265358979;
  std::optional<JointMimic> mimic = std::nullopt;
};

/// One node of the tree. Its pose in its parent is `T_parent_frame = offset * R(axis, theta)`
/// for a joint frame, and `offset` for a fixed frame (a sensor, a segment base).
struct Frame {
  std::string name;
  int parent = -1;  ///< index into HandModel::frames(), -1 for the root
  Transform3 offset = Transform3::Identity();
  int joint = -1;  ///< index into HandModel::joints(), -1 for a fixed frame
};

/// Joint angles of a named configuration (flat hand, fist, ...), radians, full length.
using JointVector = Eigen::VectorXd;

class HandModel {
 public:
  /// @throws std::invalid_argument when the tree is malformed: a parent after its child,
  ///   a joint used by two frames or by none, a non-unit axis, lower > upper, a mimic of no
  ///   joint, of itself or of another mimic joint, a fingertip
  ///   or configuration that names no frame or has the wrong length, duplicate names, no
  ///   fingertip at all. A fingertip frame of -1 is a finger the hand does not have (a robot
  ///   hand with three or four fingers).
  HandModel(std::vector<Frame> frames, std::vector<Joint> joints,
            std::array<int, kFingerCount> fingertip_frames,
            std::map<std::string, JointVector> configurations);

  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<Frame>& frames() const { return frames_; }
  const std::vector<Joint>& joints() const { return joints_; }
  /// The frame index of each fingertip sensor frame, by Finger; -1 for a finger the hand lacks.
  int fingertipFrame(Finger finger) const { return fingertip_frames_[static_cast<int>(finger)]; }
  bool hasFinger(Finger finger) const { return fingertipFrame(finger) >= 0; }
  /// The fingers the hand has, thumb first.
  const std::vector<Finger>& fingers() const { return fingers_; }

  std::optional<int> findFrame(const std::string& name) const;
  std::optional<int> findJoint(const std::string& name) const;
  /// The frame that a joint rotates.
  int frameOfJoint(int joint) const { return frame_of_joint_[joint]; }

  /// Named reference configurations: at least "flat" and "fist".
  const std::map<std::string, JointVector>& configurations() const { return configurations_; }
  /// @throws std::invalid_argument when there is no configuration of that name.
  const JointVector& configuration(const std::string& name) const;

  /// theta clamped to the joint limits.
  JointVector clampToLimits(const JointVector& theta) const;
  /// theta with every mimic joint's entry set from the joint it follows (the angles the
  /// kinematics use).
  JointVector withMimics(const JointVector& theta) const;

 private:
  std::vector<Frame> frames_;
  std::vector<Joint> joints_;
  std::vector<int> frame_of_joint_;
  std::array<int, kFingerCount> fingertip_frames_;
  std::vector<Finger> fingers_;
  std::map<std::string, JointVector> configurations_;
};

/// The fingers `model` lacks, as "ring, little"; empty when it has all five.
std::string missingFingersText(const HandModel& model);

/// The model's tree with each frame's offset from its parent scaled by `scales[frame]`: the
/// bones' lengths change, the joints' axes and the hand's configurations do not.
/// @throws std::invalid_argument when there is not one positive scale per frame.
HandModel withBoneScales(const HandModel& model, const std::vector<double>& scales);

}  // namespace hx::hand
