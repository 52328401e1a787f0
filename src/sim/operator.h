// SPDX-License-Identifier: MIT
/// @file The simulated operator: follows a scenario's strokes with the index fingertip,
/// pressing while in contact and lifting between strokes. The wrist follows the path smoothly
/// and a little late, with tremor; the finger joints are solved from the hand model so that
/// the fingertip is exactly on the path.
#pragma once

#include <array>

#include "core/clock.h"
#include "hand/hand_model.h"
#include "sim/scenario.h"

namespace hx::sim {

struct OperatorState {
  hand::JointVector theta;   ///< true joint angles (radians)
  Transform3 T_world_wrist;  ///< true pose of the hand model's root
  std::array<double, hand::kFingerCount> force_N{};
  Vector3 target_world = Vector3::Zero();  ///< where the index fingertip is meant to be
  bool in_contact = false;
};

class SimulatedOperator {
 public:
  SimulatedOperator(const Scenario& scenario, const hand::HandModel& model);
  /// The operator at time t since the start of the exploration (after calibration).
  OperatorState at(Timestamp t) const;
  /// The true pose of the hand model's root at time t: at(t).T_world_wrist without the finger IK.
  Transform3 wristAt(Timestamp t) const;
  /// The fingertip target at time t and whether it touches the object then.
  Vector3 target(double t_s, bool& contact) const;

 private:
  const Scenario& scenario_;
  const hand::HandModel& model_;
  double speed_m_s_ = 0.0;
  std::vector<double> stroke_start_s_;
  hand::JointVector pointing_;  // the hand's shape while tracing
  Matrix3 R_world_wrist_;
  Vector3 p_wrist_tip_pointing_;
  std::vector<int> ik_joints_;
  double tremor_phase_[3]{};
};

}  // namespace hx::sim
