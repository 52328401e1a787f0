// SPDX-License-Identifier: MIT
/// @file Forward kinematics of a HandModel: every frame and the five fingertip sensor poses,
/// in the wrist frame and, given the band pose, in the world.
///
/// The fingertip sensor in the world is `T_world_band * T_band_wrist * T_wrist_tip(theta)`
/// (PAPER-NOTES section 2): the band pose comes from the stereo tracker, `T_band_wrist` is
/// the fixed offset of the setup, and `T_wrist_tip` is the forward kinematics here.
#pragma once

#include <array>
#include <vector>

#include "core/transform.h"
#include "hand/hand_model.h"

namespace hx::hand {

/// The pose of every frame of `model` in the wrist (root) frame, for joint angles `theta`
/// (radians), into `T_wrist_frames` (resized to the number of frames). A mimic joint turns
/// by its rule (HandModel::withMimics()), whatever theta holds for it. This overload does
/// not allocate once the output has the right size: it is the hot path.
/// @throws std::invalid_argument when theta has the wrong size or a non-finite entry.
void forwardKinematics(const HandModel& model, const JointVector& theta,
                       std::vector<Transform3>& T_wrist_frames);

/// As above, returning the poses.
std::vector<Transform3> forwardKinematics(const HandModel& model, const JointVector& theta);

/// The five fingertip sensor poses `T_wrist_tip` in the wrist frame, by Finger. A finger the hand
/// lacks has a pose of NaN: nothing may be taken from it.
std::array<Transform3, kFingerCount> fingertipPoses(const HandModel& model, const JointVector& theta);

/// The unit direction `finger`'s pad faces (wrist frame): the way its fingertip moves as the
/// finger's outermost joint flexes (turns positively, as every joint of the human model and of
/// the shipped URDF hands does towards a fist). A touched surface's outward normal at the
/// contact is its opposite. NaN for a finger the hand lacks.
Vector3 padDirection(const HandModel& model, const JointVector& theta, Finger finger);

/// The unit direction of `finger`'s last segment (wrist frame): from the frame its outermost
/// joint turns to the fingertip, the way the fingertip's end points. NaN for a finger the hand lacks.
Vector3 fingertipDirection(const HandModel& model, const JointVector& theta, Finger finger);

/// The five fingertip sensor poses in the world:
/// `T_world_tip = T_world_band * T_band_wrist * T_wrist_tip(theta)`.
std::array<Transform3, kFingerCount> fingertipPosesInWorld(const HandModel& model, const JointVector& theta,
                                                           const Transform3& T_world_band,
                                                           const Transform3& T_band_wrist);

/// Where a band sits on any hand's wrist, as a person wears theirs (defaultT_band_wrist() for
/// the human model): its x along the fingers (the root to the middle fingertip in the "flat"
/// configuration), 45 mm behind the root; its y halfway between the back of the hand (away
/// from where the fingers curl in "fist") and the thumb's side. Two hands whose bands coincide
/// are held alike, whatever their joints. A hand without a middle finger points along its
/// first other finger; one without a thumb has its thumb's side where its index finger is
/// (its first finger, seen from its last).
Transform3 bandMountOf(const HandModel& model);

}  // namespace hx::hand
