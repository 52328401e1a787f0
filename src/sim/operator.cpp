// SPDX-License-Identifier: MIT
#include "sim/operator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/error.h"
#include "core/units.h"
#include "hand/inverse_kinematics.h"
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

/// The horizontal unit vector from the axis out to p, or zero on the axis.
Vector3 outwards(const Vector3& p, const Vector3& axis) {
  Vector3 out(p.x() - axis.x(), p.y() - axis.y(), 0.0);
  return out.norm() > 1e-3 ? Vector3(out.normalized()) : Vector3::Zero();
}

/// The point a fraction u of the way along a polyline, by length.
Vector3 alongPath(const std::vector<Vector3>& path, double u) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return alongStroke(path, u * length);
}

// The wrist's orientation that points a robot hand's `finger` along -x and 40 degrees down
// with its palm (the side its fingers curl to) down, as the person's hand comes in.
Matrix3 robotApproach(const hand::HandModel& model, hand::Finger finger, const hand::JointVector& pose) {
  const int f = static_cast<int>(finger);
  const Vector3 tip = hand::fingertipPoses(model, pose)[f].translation();
  const Vector3 curled = hand::fingertipPoses(model, model.configuration("fist"))[f].translation();
  const Vector3 along = tip.normalized();
  Vector3 palm = curled - tip;
  palm = (palm - palm.dot(along) * along).normalized();
  Matrix3 A;  // in the wrist frame: along the finger, sideways, the palm's normal
  A << along, palm.cross(along), palm;
  const double pitch = degToRad(40.0);
  const Vector3 x_world(-std::cos(pitch), 0.0, -std::sin(pitch));
  const Vector3 palm_world(std::sin(pitch), 0.0, -std::cos(pitch));
  Matrix3 B;
  B << x_world, palm_world.cross(x_world), palm_world;
  return B * A.transpose();
}

}  // namespace

hand::JointVector robotPointingPose(const hand::HandModel& model, hand::Finger finger) {
  hand::JointVector pose = hand::JointVector::Zero(model.dof());
  const std::vector<int> own = hand::fingerChainJoints(model, finger);
  for (hand::Finger other : model.fingers()) {
    if (other == finger) continue;
    for (int j : hand::fingerChainJoints(model, other)) {
      if (std::find(own.begin(), own.end(), j) == own.end()) pose[j] = 0.8 * model.joints()[j].upper_rad;
    }
  }
  for (int j : own) {
    const double zero = std::clamp(0.0, model.joints()[j].lower_rad, model.joints()[j].upper_rad);
    pose[j] = zero + 0.12 * (model.joints()[j].upper_rad - zero);
  }
  return model.withMimics(model.clampToLimits(pose));
}

SimulatedOperator::SimulatedOperator(const Scenario& scenario, const hand::HandModel& model,
                                     OperatorBody body)
    : scenario_(scenario),
      model_(model),
      body_(body),
      strokes_(scenario.strokes),
      stroke_facing_(scenario.stroke_facing) {
  const double transitions = scenario.transition_s * static_cast<double>(scenario.strokes.size() - 1);
  const double fill_speed_m_s = scenario.pathLength() / (scenario.duration_s - transitions);
  // At a faster pace the operator is done early and holds the hand above the end.
  speed_m_s_ = scenario.pace_m_s > 0.0 ? std::max(scenario.pace_m_s, fill_speed_m_s) : fill_speed_m_s;
  // Guided, the person starts where the sweep would, and goes on where the guide asks.
  if (scenario.strategy == Scenario::Strategy::kGuided) {
    strokes_.resize(1);
    stroke_facing_.resize(std::min<std::size_t>(stroke_facing_.size(), 1));
  }
  double t = 0.0;
  for (const Stroke& stroke : strokes_) {
    stroke_start_s_.push_back(t);
    t += strokeLength(stroke) / speed_m_s_ + scenario.transition_s;
  }

  // Fingers pointing along -x and 40 deg down, palm down: the hand comes from the +x side.
  const double pitch = degToRad(40.0);
  const Vector3 x(-std::cos(pitch), 0.0, -std::sin(pitch));
  const Vector3 z(-std::sin(pitch), 0.0, std::cos(pitch));
  Matrix3 R_world_wrist;
  R_world_wrist << x, z.cross(x), z;
  const auto robotTracerFor = [&](hand::Finger finger) {
    // The arm puts the fingertip where it is sent: the finger's joints only settle the rest.
    Tracer tracer;
    tracer.pose = robotPointingPose(model, finger);
    tracer.p_wrist_tip = hand::fingertipPoses(model, tracer.pose)[static_cast<int>(finger)].translation();
    tracer.R_world_wrist = robotApproach(model, finger, tracer.pose);
    tracer.ik_joints = hand::fingerChainJoints(model, finger);
    return tracer;
  };
  const auto tracerFor = [&](hand::Finger finger) {
    if (body_ == OperatorBody::kRobot) return robotTracerFor(finger);
    // The model's "point" pose with the tracing finger out and slightly bent, the others
    // curled as in a fist; the thumb traces from a fist.
    Tracer tracer;
    tracer.pose = model.configuration(finger == hand::Finger::kThumb ? "fist" : "point");
    const hand::JointVector& fist = model.configuration("fist");
    const auto set = [&](const std::string& joint, double degrees) {
      if (const auto j = model.findJoint(joint)) tracer.pose[*j] = degToRad(degrees);
    };
    const std::string name = hand::fingerName(finger);
    if (finger == hand::Finger::kThumb) {
      for (const char* joint : {"thumb_cmc_flexion", "thumb_cmc_abduction", "thumb_cmc_rotation",
                                "thumb_mcp_flexion", "thumb_ip"}) {
        set(joint, 0.0);
      }
      set("thumb_cmc_abduction", 20);
      set("thumb_mcp_flexion", 10);
      set("thumb_ip", 15);
    } else {
      if (finger != hand::Finger::kIndex) {
        for (const char* joint : {"index_mcp_flexion", "index_pip", "index_dip"}) {
          if (const auto j = model.findJoint(joint)) tracer.pose[*j] = fist[*j];
        }
      }
      set(name + "_mcp_flexion", 15);
      set(name + "_pip", 25);
      set(name + "_dip", 12);
    }
    tracer.p_wrist_tip = hand::fingertipPoses(model, tracer.pose)[static_cast<int>(finger)].translation();
    tracer.R_world_wrist = R_world_wrist;
    if (finger != hand::Finger::kIndex) {
      // Turned about the back of the hand so that this fingertip leads as the index would.
      const Vector3 index_tip =
          tracers_.empty() ? hand::fingertipPoses(
                                 model, model.configuration("point"))[static_cast<int>(hand::Finger::kIndex)]
                                 .translation()
                           : tracers_.front().p_wrist_tip;
      const double turn = std::atan2(tracer.p_wrist_tip.y(), tracer.p_wrist_tip.x()) -
                          std::atan2(index_tip.y(), index_tip.x());
      tracer.R_world_wrist = R_world_wrist * Eigen::AngleAxisd(-turn, Vector3::UnitZ()).toRotationMatrix();
    }
    std::vector<std::string> joints{"wrist_flexion", "wrist_deviation"};
    if (finger == hand::Finger::kThumb) {
      for (const char* joint : {"thumb_cmc_flexion", "thumb_cmc_abduction", "thumb_mcp_flexion", "thumb_ip"})
        joints.emplace_back(joint);
    } else {
      for (const char* joint : {"_mcp_abduction", "_mcp_flexion", "_pip", "_dip"})
        joints.push_back(name + joint);
    }
    for (const std::string& joint : joints) {
      if (const auto j = model.findJoint(joint)) tracer.ik_joints.push_back(*j);
    }
    return tracer;
  };
  for (hand::Finger finger : scenario.fingers) {
    if (!model.hasFinger(finger)) {
      throwInvalidArgument("hx::sim::SimulatedOperator()",
                           std::string("the scenario traces with the ") + hand::fingerName(finger) +
                               " finger, which the hand has not (it has no " +
                               hand::missingFingersText(model) + "): name others in operator.fingers");
    }
  }
  // Every finger's tracer, so that a guided stroke added later finds its finger's.
  for (hand::Finger finger : scenario.fingers) {
    if (std::find(tracer_finger_.begin(), tracer_finger_.end(), finger) != tracer_finger_.end()) continue;
    tracers_.push_back(tracerFor(finger));
    tracer_finger_.push_back(finger);
  }
  for (std::size_t i = 0; i < strokes_.size(); ++i) tracer_of_stroke_.push_back(tracerOfStroke(i));

  if (scenario.around_object && !scenario.surface.vertices.empty()) {
    const auto [low, high] = scenario.surface.bounds();
    axis_ = 0.5 * (low + high);
    top_z_ = high.z();
    half_width_ = 0.5 * (high - low).head<2>().minCoeff();
    for (const Stroke& stroke : strokes_) ring_.push_back(passesBeside(stroke));
    // A stroke on a flank (a handle's) is met from beside, as a ring is.
    for (std::size_t i = 0; i < std::min(ring_.size(), stroke_facing_.size()); ++i)
      if (!stroke_facing_[i].isZero()) ring_[i] = true;
  } else {
    ring_.assign(strokes_.size(), false);
  }
  inside_.assign(strokes_.size(), false);
  const std::size_t inside = scenario.strategy == Scenario::Strategy::kGuided ? 0 : scenario.inside_strokes;
  std::fill(inside_.end() - static_cast<std::ptrdiff_t>(std::min(inside, inside_.size())), inside_.end(),
            true);

  std::mt19937_64 rng(scenario.seed * 31 + 7);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  for (double& p : tremor_phase_) p = phase(rng);
}

std::size_t SimulatedOperator::tracerOfStroke(std::size_t stroke) const {
  const hand::Finger finger = scenario_.fingers[stroke % scenario_.fingers.size()];
  return static_cast<std::size_t>(std::find(tracer_finger_.begin(), tracer_finger_.end(), finger) -
                                  tracer_finger_.begin());
}

double SimulatedOperator::tracingEnd_s() const {
  return stroke_start_s_.back() + strokeLength(strokes_.back()) / speed_m_s_;
}

bool SimulatedOperator::passesBeside(const Stroke& stroke) const {
  if (!scenario_.around_object || scenario_.surface.vertices.empty()) return false;
  double nearest = 1e300;
  for (const Vector3& p : stroke) nearest = std::min(nearest, (p - axis_).head<2>().norm());
  return nearest > 0.25 * half_width_;
}

void SimulatedOperator::addStroke(const Stroke& stroke, std::vector<Vector3> facing) {
  if (stroke.size() < 2)
    throwInvalidArgument("hx::sim::SimulatedOperator::addStroke()", "a stroke needs two points");
  if (!facing.empty() && facing.size() != stroke.size())
    throwInvalidArgument("hx::sim::SimulatedOperator::addStroke()", "expected a facing for every point");
  point_facing_.resize(strokes_.size());
  const bool faced = !facing.empty();
  point_facing_.push_back(std::move(facing));
  stroke_start_s_.push_back(tracingEnd_s() + scenario_.transition_s);
  strokes_.push_back(stroke);
  tracer_of_stroke_.push_back(tracerOfStroke(strokes_.size() - 1));
  ring_.push_back(faced || passesBeside(stroke));
  inside_.push_back(false);
}

std::size_t SimulatedOperator::strokeAt(double t_s) const {
  std::size_t i = 0;
  while (i + 1 < strokes_.size() && t_s >= stroke_start_s_[i + 1]) ++i;
  return i;
}

Vector3 SimulatedOperator::facing(std::size_t stroke, const Vector3& p_world) const {
  if (stroke < point_facing_.size() && !point_facing_[stroke].empty()) {
    const Stroke& points = strokes_[stroke];
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
      if ((points[i] - p_world).squaredNorm() < (points[nearest] - p_world).squaredNorm()) nearest = i;
    return point_facing_[stroke][nearest];
  }
  if (stroke < stroke_facing_.size() && !stroke_facing_[stroke].isZero()) return stroke_facing_[stroke];
  return outwards(p_world, axis_);
}

Vector3 SimulatedOperator::transition(std::size_t stroke, double u) const {
  const Vector3 from = strokes_[stroke].back();
  const Vector3 to = strokes_[stroke + 1].front();
  if (!scenario_.around_object) {
    // Lift, move over, lower.
    const double lift = smoothstep(u / 0.25) * (1.0 - smoothstep((u - 0.75) / 0.25));
    return from + smoothstep((u - 0.25) / 0.5) * (to - from) + scenario_.hover_m * lift * Vector3::UnitZ();
  }
  // Off the surface, outwards and up; then beside the object from ring to ring on the same
  // side, or else over its top; then in to the next stroke.
  // Inside an opening, off the wall is inwards, and the way to any other stroke is up over the rim.
  const double hover = scenario_.hover_m;
  const auto off = [&](const Vector3& p, std::size_t of_stroke) {
    return Vector3(p + hover * ((inside_[of_stroke] ? -1.0 : 1.0) * facing(of_stroke, p) + Vector3::UnitZ()));
  };
  const Vector3 from_off = off(from, stroke), to_off = off(to, stroke + 1);
  std::vector<Vector3> path{from, from_off};
  const bool beside = ring_[stroke] && ring_[stroke + 1] && !inside_[stroke] && !inside_[stroke + 1] &&
                      facing(stroke, from).dot(facing(stroke + 1, to)) > 0.85;
  if (!beside) {
    const double over_z = std::max({top_z_ + hover, from_off.z(), to_off.z()});
    path.emplace_back(from_off.x(), from_off.y(), over_z);
    path.emplace_back(to_off.x(), to_off.y(), over_z);
  }
  path.push_back(to_off);
  path.push_back(to);
  return alongPath(path, smoothstep(u));
}

Vector3 SimulatedOperator::target(double t_s, bool& contact) const {
  const std::size_t n = strokes_.size();
  const std::size_t i = strokeAt(t_s);
  const Stroke& stroke = strokes_[i];
  const double tracing_s = strokeLength(stroke) / speed_m_s_;
  const double within = std::max(0.0, t_s - stroke_start_s_[i]);
  const double half_transition_s = 0.5 * scenario_.transition_s;
  if (within <= tracing_s || i + 1 == n) {
    contact = within <= tracing_s;
    if (contact) return alongStroke(stroke, within * speed_m_s_);
    // After the last stroke: lifting, then hovering; out of an opening, above its rim.
    const double lift = smoothstep((within - tracing_s) / half_transition_s);
    if (!inside_[i]) return stroke.back() + scenario_.hover_m * lift * Vector3::UnitZ();
    const Vector3 off_wall = -scenario_.hover_m * outwards(stroke.back(), axis_);
    return stroke.back() +
           lift * (off_wall + (top_z_ + scenario_.hover_m - stroke.back().z()) * Vector3::UnitZ());
  }
  contact = false;
  return transition(i, (within - tracing_s) / scenario_.transition_s);
}

Matrix3 SimulatedOperator::orientation(const Tracer& tracer, std::size_t stroke,
                                       const Vector3& p_world) const {
  const Vector3 out = facing(stroke, p_world);
  const double heading = std::atan2(out.y(), out.x());
  if (inside_[stroke]) {
    // Reaching into an opening from above: the finger points out at the wall and steeply down
    // (70 degrees, not the 40 of a hand coming from beside), the wrist over the far rim.
    return Eigen::AngleAxisd(heading + std::numbers::pi, Vector3::UnitZ()).toRotationMatrix() *
           Eigen::AngleAxisd(-degToRad(30.0), Vector3::UnitY()).toRotationMatrix() * tracer.R_world_wrist;
  }
  if (!ring_[stroke]) return tracer.R_world_wrist;
  return Eigen::AngleAxisd(heading, Vector3::UnitZ()).toRotationMatrix() * tracer.R_world_wrist;
}

SimulatedOperator::Grip SimulatedOperator::gripAt(double t_s) const {
  const std::size_t i = strokeAt(t_s);
  const Stroke& stroke = strokes_[i];
  const double within = std::max(0.0, t_s - stroke_start_s_[i]);
  const double tracing_s = strokeLength(stroke) / speed_m_s_;
  Grip grip;
  grip.from_tracer = grip.to_tracer = tracer_of_stroke_[i];
  const Tracer& tracer = tracers_[grip.from_tracer];
  if (within <= tracing_s || i + 1 == strokes_.size()) {
    bool contact = false;
    grip.pose = tracer.pose;
    grip.R_world_wrist = orientation(tracer, i, target(t_s, contact));
    grip.p_wrist_tip = tracer.p_wrist_tip;
    return grip;
  }
  // Between strokes the hand turns and reshapes from this stroke's finger to the next one's.
  grip.to_tracer = tracer_of_stroke_[i + 1];
  const Tracer& next = tracers_[grip.to_tracer];
  grip.blend = smoothstep((within - tracing_s) / scenario_.transition_s);
  const double w = grip.blend;
  grip.pose = (1.0 - w) * tracer.pose + w * next.pose;
  grip.p_wrist_tip = (1.0 - w) * tracer.p_wrist_tip + w * next.p_wrist_tip;
  const Quaternion from(orientation(tracer, i, stroke.back()));
  const Quaternion to(orientation(next, i + 1, strokes_[i + 1].front()));
  grip.R_world_wrist = from.slerp(w, to).toRotationMatrix();
  return grip;
}

Transform3 SimulatedOperator::wristAt(Timestamp t) const {
  // A person's wrist follows where the fingertip was a moment ago, with physiological tremor;
  // a robot's arm is where it is sent.
  if (body_ == OperatorBody::kRobot) {
    bool ignored = false;
    const Vector3 p_world = target(t.seconds(), ignored);
    const Grip grip = gripAt(t.seconds());
    return makeTransform(Quaternion(grip.R_world_wrist), p_world - grip.R_world_wrist * grip.p_wrist_tip);
  }
  const double lagged_s = std::max(0.0, t.seconds() - 0.1);
  bool ignored = false;
  const Vector3 lagged = target(lagged_s, ignored);
  const Grip grip = gripAt(lagged_s);
  Vector3 tremor = Vector3::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    tremor[axis] = scenario_.tremor_m *
                   std::sin(2.0 * std::numbers::pi * (9.0 + axis) * t.seconds() + tremor_phase_[axis]);
  }
  return makeTransform(Quaternion(grip.R_world_wrist),
                       lagged - grip.R_world_wrist * grip.p_wrist_tip + tremor);
}

hand::JointVector SimulatedOperator::solve(const Tracer& tracer, hand::Finger finger,
                                           const hand::JointVector& start,
                                           const Vector3& p_wrist_target) const {
  // On the tracer's joints, pulled gently towards `start`.
  return hand::reachFingertip(model_, finger, p_wrist_target, start, tracer.ik_joints);
}

OperatorState SimulatedOperator::at(Timestamp t) const {
  OperatorState state;
  bool contact = false;
  state.target_world = target(t.seconds(), contact);
  state.in_contact = contact;
  state.T_world_wrist = wristAt(t);
  const Grip grip = gripAt(t.seconds());
  const hand::Finger from = tracer_finger_[grip.from_tracer], to = tracer_finger_[grip.to_tracer];
  state.finger = grip.blend < 0.5 ? from : to;

  const Vector3 p_wrist_target = state.T_world_wrist.inverse() * state.target_world;
  if (grip.from_tracer == grip.to_tracer) {
    state.theta = solve(tracers_[grip.from_tracer], from, grip.pose, p_wrist_target);
  } else {
    // Changing fingers in the air: each finger's solution weighs as its share of the grip, so
    // that the joints move smoothly from one tracing finger to the next.
    const hand::JointVector from_theta = solve(tracers_[grip.from_tracer], from, grip.pose, p_wrist_target);
    const hand::JointVector to_theta = solve(tracers_[grip.to_tracer], to, grip.pose, p_wrist_target);
    state.theta = model_.clampToLimits(grip.pose + (1.0 - grip.blend) * (from_theta - grip.pose) +
                                       grip.blend * (to_theta - grip.pose));
  }
  state.force_N[static_cast<int>(state.finger)] = contact ? 2.0 : 0.0;
  return state;
}

}  // namespace hx::sim
