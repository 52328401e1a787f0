// SPDX-License-Identifier: MIT
#include "sim/operator.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <numbers>
#include <random>

#include "core/units.h"
#include "hand/kinematics.h"

namespace hx::sim {

namespace {

double strokeLength(const Stroke& stroke) {
  double length = 0.0;
  for (std::size_t i = 1; i < stroke.size(); ++i) length += (stroke[i] - stroke[i - 1]).norm();
  return length;
}

Vector3 alongStroke(const Stroke& stroke, double distance) {
  for (std::size_t i = 1; i < stroke.size(); ++i) {
    const double piece = (stroke[i] - stroke[i - 1]).norm();
    if (distance <= piece || i + 1 == stroke.size()) {
      return stroke[i - 1] +
             std::clamp(distance / std::max(piece, 1e-12), 0.0, 1.0) * (stroke[i] - stroke[i - 1]);
    }
    distance -= piece;
  }
  return stroke.back();
}

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

}  // namespace

SimulatedOperator::SimulatedOperator(const Scenario& scenario, const hand::HandModel& model)
    : scenario_(scenario), model_(model) {
  const double transitions = scenario.transition_s * static_cast<double>(scenario.strokes.size() - 1);
  const double fill_speed_m_s = scenario.pathLength() / (scenario.duration_s - transitions);
  // At a faster pace the operator is done early and holds the hand above the end.
  speed_m_s_ = scenario.pace_m_s > 0.0 ? std::max(scenario.pace_m_s, fill_speed_m_s) : fill_speed_m_s;
  double t = 0.0;
  for (const Stroke& stroke : scenario.strokes) {
    stroke_start_s_.push_back(t);
    t += strokeLength(stroke) / speed_m_s_ + scenario.transition_s;
  }
  // Pointing: the model's "point" pose with the index slightly bent.
  pointing_ = model.configuration("point");
  const auto set = [&](const char* joint, double degrees) {
    if (const auto j = model.findJoint(joint)) pointing_[*j] = degToRad(degrees);
  };
  set("index_mcp_flexion", 15);
  set("index_pip", 25);
  set("index_dip", 12);
  // Fingers pointing along -x and 40 deg down, palm down: the hand comes from the +x side.
  const double pitch = degToRad(40.0);
  const Vector3 x(-std::cos(pitch), 0.0, -std::sin(pitch));
  const Vector3 z(-std::sin(pitch), 0.0, std::cos(pitch));
  R_world_wrist_ << x, z.cross(x), z;
  p_wrist_tip_pointing_ =
      hand::fingertipPoses(model, pointing_)[static_cast<int>(hand::Finger::kIndex)].translation();
  for (const char* joint : {"wrist_flexion", "wrist_deviation", "index_mcp_abduction", "index_mcp_flexion",
                            "index_pip", "index_dip"}) {
    if (const auto j = model.findJoint(joint)) ik_joints_.push_back(*j);
  }
  std::mt19937_64 rng(scenario.seed * 31 + 7);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  for (double& p : tremor_phase_) p = phase(rng);
}

Vector3 SimulatedOperator::target(double t_s, bool& contact) const {
  const std::size_t n = scenario_.strokes.size();
  std::size_t i = 0;
  while (i + 1 < n && t_s >= stroke_start_s_[i + 1]) ++i;
  const Stroke& stroke = scenario_.strokes[i];
  const double tracing_s = strokeLength(stroke) / speed_m_s_;
  const double within = std::max(0.0, t_s - stroke_start_s_[i]);
  const double half_transition_s = 0.5 * scenario_.transition_s;
  if (within <= tracing_s || i + 1 == n) {
    contact = within <= tracing_s;
    if (contact) return alongStroke(stroke, within * speed_m_s_);
    // After the last stroke: lifting, then hovering.
    return stroke.back() +
           scenario_.hover_m * smoothstep((within - tracing_s) / half_transition_s) * Vector3::UnitZ();
  }
  // Between strokes: lift, move over, lower.
  contact = false;
  const double u = (within - tracing_s) / scenario_.transition_s;
  const Vector3 from = stroke.back();
  const Vector3 to = scenario_.strokes[i + 1].front();
  const double lift = smoothstep(u / 0.25) * (1.0 - smoothstep((u - 0.75) / 0.25));
  return from + smoothstep((u - 0.25) / 0.5) * (to - from) + scenario_.hover_m * lift * Vector3::UnitZ();
}

Transform3 SimulatedOperator::wristAt(Timestamp t) const {
  // The wrist follows where the fingertip was a moment ago, with physiological tremor.
  bool ignored = false;
  const Vector3 lagged = target(std::max(0.0, t.seconds() - 0.1), ignored);
  Vector3 tremor = Vector3::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    tremor[axis] = scenario_.tremor_m *
                   std::sin(2.0 * std::numbers::pi * (9.0 + axis) * t.seconds() + tremor_phase_[axis]);
  }
  return makeTransform(Quaternion(R_world_wrist_), lagged - R_world_wrist_ * p_wrist_tip_pointing_ + tremor);
}

OperatorState SimulatedOperator::at(Timestamp t) const {
  OperatorState state;
  bool contact = false;
  state.target_world = target(t.seconds(), contact);
  state.in_contact = contact;
  state.T_world_wrist = wristAt(t);

  // Damped least squares on the wrist and index joints, pulled gently towards pointing.
  const Vector3 p_wrist_target = state.T_world_wrist.inverse() * state.target_world;
  hand::JointVector theta = pointing_;
  const int tip = model_.fingertipFrame(hand::Finger::kIndex);
  std::vector<Transform3> frames;
  const auto tipOf = [&](const hand::JointVector& q) {
    hand::forwardKinematics(model_, q, frames);
    return Vector3(frames[tip].translation());
  };
  const int k = static_cast<int>(ik_joints_.size());
  for (int iteration = 0; iteration < 12; ++iteration) {
    const Vector3 p = tipOf(theta);
    const Vector3 r = p - p_wrist_target;
    if (r.norm() < 1e-6) break;
    Eigen::MatrixXd J(3, k);
    for (int c = 0; c < k; ++c) {
      hand::JointVector q = theta;
      q[ik_joints_[c]] += 1e-6;
      J.col(c) = (tipOf(q) - p) / 1e-6;
    }
    constexpr double kPull = 0.02;  // metres per radian of departure from pointing
    Eigen::MatrixXd H = J.transpose() * J + kPull * kPull * Eigen::MatrixXd::Identity(k, k);
    Eigen::VectorXd g = J.transpose() * r;
    for (int c = 0; c < k; ++c) g[c] += kPull * kPull * (theta[ik_joints_[c]] - pointing_[ik_joints_[c]]);
    const Eigen::VectorXd step = -H.ldlt().solve(g);
    for (int c = 0; c < k; ++c) theta[ik_joints_[c]] += step[c];
    theta = model_.clampToLimits(theta);
  }
  state.theta = theta;
  state.force_N[static_cast<int>(hand::Finger::kIndex)] = contact ? 2.0 : 0.0;
  return state;
}

}  // namespace hx::sim
