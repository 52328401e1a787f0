// SPDX-License-Identifier: MIT
/// @file The simulated operator: follows a scenario's strokes with a fingertip (the index, or
/// the scenario's fingers in turn, stroke by stroke), pressing while in contact and lifting
/// between strokes. The wrist follows the path smoothly and a little late, with tremor; the
/// finger joints are solved from the hand model so that the fingertip is exactly on the path.
/// Around a solid the hand turns to meet each ring from outside and crosses over the top; inside
/// an opening it reaches in from above.
#pragma once

#include <array>
#include <vector>

#include "core/clock.h"
#include "hand/hand_model.h"
#include "sim/scenario.h"

namespace hx::sim {

struct OperatorState {
  hand::JointVector theta;   ///< true joint angles (radians)
  Transform3 T_world_wrist;  ///< true pose of the hand model's root
  std::array<double, hand::kFingerCount> force_N{};
  Vector3 target_world = Vector3::Zero();  ///< where the tracing fingertip is meant to be
  bool in_contact = false;
  hand::Finger finger = hand::Finger::kIndex;  ///< the finger that traces (or will, between strokes)
};

/// Who moves the hand: a person (their wrist follows the path a moment late, with tremor, and
/// the hand model's own "point" pose), or a robot, whose arm puts the hand exactly where it is
/// sent, in a pointing shape made from any hand's joints (robotPointingPose()).
enum class OperatorBody { kPerson, kRobot };

/// A robot hand's pointing shape for `finger`: the finger's own joints a little way (12 %) into
/// their range from zero, every other finger's joints at 80 % of their upper limit (curled),
/// mimic joints following.
hand::JointVector robotPointingPose(const hand::HandModel& model, hand::Finger finger);

class SimulatedOperator {
 public:
  SimulatedOperator(const Scenario& scenario, const hand::HandModel& model,
                    OperatorBody body = OperatorBody::kPerson);
  /// The operator at time t since the start of the exploration (after calibration).
  OperatorState at(Timestamp t) const;
  /// The true pose of the hand model's root at time t: at(t).T_world_wrist without the finger IK.
  Transform3 wristAt(Timestamp t) const;
  /// The fingertip target at time t and whether it touches the object then.
  Vector3 target(double t_s, bool& contact) const;
  /// When the last stroke's tracing ends; after it, the hand lifts and hovers.
  double tracingEnd_s() const;
  /// One more stroke, after the last one and a transition (the finger next in turn traces it),
  /// met from beside as a ring is or, across the top, from above; with `facing` (per point,
  /// horizontal), the hand comes from there instead. Called before tracingEnd_s(), it changes
  /// nothing the operator did up to then.
  /// @throws std::invalid_argument for a stroke of fewer than two points, or a `facing` of
  ///   another length.
  void addStroke(const Stroke& stroke, std::vector<Vector3> facing = {});
  const std::vector<Stroke>& strokes() const { return strokes_; }

 private:
  /// How one finger traces: the hand's shape, the wrist's orientation with the hand coming
  /// from the +x side, where the fingertip is in the wrist frame then, and the joints the
  /// inverse kinematics moves (the wrist's and the finger's).
  struct Tracer {
    hand::JointVector pose;
    Matrix3 R_world_wrist;
    Vector3 p_wrist_tip = Vector3::Zero();
    std::vector<int> ik_joints;
  };
  /// The hand at time t: its shape and orientation, and where the tracing tip sits in the
  /// wrist frame, blended from one stroke's finger to the next over a transition.
  struct Grip {
    hand::JointVector pose;
    Matrix3 R_world_wrist;
    Vector3 p_wrist_tip;
    std::size_t from_tracer = 0, to_tracer = 0;
    double blend = 0.0;  ///< 0: from_tracer's, 1: to_tracer's
  };
  std::size_t strokeAt(double t_s) const;
  std::size_t tracerOfStroke(std::size_t stroke) const;
  /// Whether a stroke around a solid keeps away from its axis (a ring, met from beside) or
  /// passes over it (a line across the top, met from above).
  bool passesBeside(const Stroke& stroke) const;
  Grip gripAt(double t_s) const;
  /// The wrist's orientation for `tracer` with the fingertip at p_world on stroke `stroke`.
  Matrix3 orientation(const Tracer& tracer, std::size_t stroke, const Vector3& p_world) const;
  /// The horizontal way the surface faces at p_world on stroke `stroke`: its given facing, or
  /// away from the axis.
  Vector3 facing(std::size_t stroke, const Vector3& p_world) const;
  /// Between strokes, a fraction u of the way from one stroke's end to the next one's start.
  Vector3 transition(std::size_t stroke, double u) const;
  hand::JointVector solve(const Tracer& tracer, hand::Finger finger, const hand::JointVector& start,
                          const Vector3& p_wrist_target) const;

  const Scenario& scenario_;
  const hand::HandModel& model_;
  OperatorBody body_;
  std::vector<Stroke> strokes_;                     // the scenario's, or those the guide asked for
  std::vector<Vector3> stroke_facing_;              // the scenario's
  std::vector<std::vector<Vector3>> point_facing_;  // per stroke, per point, or empty
  double speed_m_s_ = 0.0;
  std::vector<double> stroke_start_s_;
  std::vector<std::size_t> tracer_of_stroke_;  // index into tracers_
  std::vector<hand::Finger> tracer_finger_;
  std::vector<Tracer> tracers_;
  std::vector<bool> ring_;          // per stroke: it goes around the object's axis, or beside it
  std::vector<bool> inside_;        // per stroke: it runs inside the object's opening
  Vector3 axis_ = Vector3::Zero();  // a point on the solid's vertical axis
  double half_width_ = 0.0;         // the solid's, its narrower horizontal half extent
  double top_z_ = 0.0;              // the solid's highest point
  double tremor_phase_[3]{};
};

}  // namespace hx::sim
