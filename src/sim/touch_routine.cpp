// SPDX-License-Identifier: MIT
#include "sim/touch_routine.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/units.h"
#include "explore/touch_collector.h"
#include "hand/inverse_kinematics.h"
#include "hand/kinematics.h"

namespace hx::sim {

namespace {

double easeInOut(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

// A hand shape for touching with `finger`: that finger out and bent by a random amount, the
// others curled out of the way as in the tracers' poses; the wrist a little flexed or turned.
hand::JointVector touchingPose(const hand::HandModel& hand, hand::Finger finger, std::mt19937_64& rng) {
  const auto uniform = [&](double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(rng);
  };
  hand::JointVector theta = hand.configuration(finger == hand::Finger::kThumb ? "fist" : "point");
  const hand::JointVector& fist = hand.configuration("fist");
  const auto set = [&](const std::string& joint, double degrees) {
    if (const auto j = hand.findJoint(joint)) theta[*j] = degToRad(degrees);
  };
  const std::string name = hand::fingerName(finger);
  if (finger == hand::Finger::kThumb) {
    set("thumb_cmc_flexion", uniform(-5, 20));
    set("thumb_cmc_abduction", uniform(10, 35));
    set("thumb_cmc_rotation", uniform(0, 20));
    set("thumb_mcp_flexion", uniform(0, 30));
    set("thumb_ip", uniform(0, 45));
  } else {
    if (finger != hand::Finger::kIndex) {
      for (const char* joint : {"index_mcp_flexion", "index_pip", "index_dip"}) {
        if (const auto j = hand.findJoint(joint)) theta[*j] = fist[*j];
      }
    }
    const double pip = uniform(5, 80);
    set(name + "_mcp_abduction", uniform(-8, 8));
    set(name + "_mcp_flexion", uniform(0, 50));
    set(name + "_pip", pip);
    set(name + "_dip", 0.65 * pip + uniform(-6, 6));
  }
  set("wrist_flexion", uniform(-20, 20));
  set("wrist_deviation", uniform(-10, 10));
  return hand.clampToLimits(theta);
}

// A robot's shape for touching with `finger`: its pointing shape with that finger's own joints
// bent a random share (5 to 45 %) of their range from zero.
hand::JointVector robotTouchingPose(const hand::HandModel& hand, hand::Finger finger, std::mt19937_64& rng) {
  hand::JointVector theta = robotPointingPose(hand, finger);
  for (int j : hand::fingerChainJoints(hand, finger)) {
    const hand::Joint& joint = hand.joints()[j];
    const double zero = std::clamp(0.0, joint.lower_rad, joint.upper_rad);
    theta[j] = zero + std::uniform_real_distribution<double>(0.05, 0.45)(rng) * (joint.upper_rad - zero);
  }
  return hand.withMimics(theta);
}

// The index fingertip of the reference pose the others lead as: a person's "point", a robot's
// pointing shape.
Vector3 indexTipOfPointing(const hand::HandModel& hand, OperatorBody body) {
  const hand::JointVector pose = body == OperatorBody::kRobot ? robotPointingPose(hand, hand::Finger::kIndex)
                                                              : hand.configuration("point");
  return hand::fingertipPoses(hand, pose)[static_cast<int>(hand::Finger::kIndex)].translation();
}

}  // namespace

TouchingOperator::TouchingOperator(const hand::HandModel& hand, const vision::CalibrationSheet& sheet,
                                   const Transform3& T_world_sheet, const TouchRoutineOptions& options,
                                   std::uint64_t seed,
                                   const std::function<bool(const Transform3& T_world_wrist)>& band_in_view)
    : hand_(hand), options_(options) {
  std::mt19937_64 rng(seed * 0x2545F4914F6CDD1DULL + 0x70C4);
  const auto uniform = [&](double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(rng);
  };
  std::normal_distribution<double> aim(0.0, options.aim_sd_m);
  for (double& phase : tremor_phase_) phase = uniform(0.0, 2.0 * std::numbers::pi);

  const std::vector<explore::TouchPromptPlan> plan =
      !options.plan.empty()
          ? options.plan
          : explore::planTouches(
                sheet,
                {options.touches, options.free_touch_every, options.touches_per_finger, hand.fingers()}, rng);

  const Vector3 index_tip_point = indexTipOfPointing(hand, options.body);
  double t = 0.0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    TouchPrompt prompt;
    prompt.finger = plan[i].finger;
    if (plan[i].dot < 0) {
      // Anywhere on the table around the sheet.
      prompt.p_world_aim = T_world_sheet * Vector3(uniform(-0.04, sheet.width_m + 0.04),
                                                   uniform(-0.04, sheet.height_m + 0.04), 0.0);
    } else {
      prompt.dot = plan[i].dot;
      prompt.p_world_aim = T_world_sheet * (sheet.dot(prompt.dot) + Vector3(aim(rng), aim(rng), 0.0));
    }
    const int f = static_cast<int>(prompt.finger);
    // A pose and a turn of the hand that put this fingertip lowest, its pad down, the wrist
    // well above the table; the hand comes from the +x side, pitched down, as when tracing.
    for (int attempt = 0; attempt < 200; ++attempt) {
      prompt.theta = options.body == OperatorBody::kRobot ? robotTouchingPose(hand, prompt.finger, rng)
                                                          : touchingPose(hand, prompt.finger, rng);
      const std::array<Transform3, hand::kFingerCount> tips = hand::fingertipPoses(hand, prompt.theta);
      const double pitch = degToRad(uniform(30, 55));
      const Vector3 x(-std::cos(pitch), 0.0, -std::sin(pitch));
      const Vector3 z(-std::sin(pitch), 0.0, std::cos(pitch));
      Matrix3 R;
      R << x, z.cross(x), z;
      // Turned about the back of the hand so that this fingertip leads as the index would.
      const Vector3& tip = tips[f].translation();
      const double lead = std::atan2(tip.y(), tip.x()) - std::atan2(index_tip_point.y(), index_tip_point.x());
      R = Eigen::AngleAxisd(degToRad(uniform(-20, 20)), Vector3::UnitZ()).toRotationMatrix() * R *
          Eigen::AngleAxisd(-lead, Vector3::UnitZ()).toRotationMatrix() *
          Eigen::AngleAxisd(degToRad(uniform(-15, 15)), Vector3::UnitX()).toRotationMatrix();
      bool clear = (R * tips[f].linear()).col(2).z() > 0.2 && (R * -tip).z() > 0.04;
      for (hand::Finger other : hand.fingers()) {
        const int o = static_cast<int>(other);
        if (o != f) clear = clear && (R * (tips[o].translation() - tip)).z() > 0.012;
      }
      prompt.R_world_wrist = R;
      if (clear && band_in_view) {
        Transform3 T_world_wrist = Transform3::Identity();
        T_world_wrist.linear() = R;
        T_world_wrist.translation() = prompt.p_world_aim - R * tip;
        clear = band_in_view(T_world_wrist);
      }
      if (clear) break;
    }
    prompt.start_s = t;
    prompt.press_start_s = t + options.approach_s + options.descend_s;
    prompt.press_end_s = prompt.press_start_s + options.press_s;
    prompt.end_s = prompt.press_end_s + options.lift_s;
    t = prompt.end_s;
    prompts_.push_back(std::move(prompt));
  }
}

bool TouchingOperator::nearPress(double t_s, double lead_s) const {
  const auto it =
      std::upper_bound(prompts_.begin(), prompts_.end(), t_s,
                       [](double time, const TouchPrompt& prompt) { return time < prompt.end_s; });
  return it != prompts_.end() && t_s >= it->press_start_s - lead_s;
}

OperatorState TouchingOperator::at(Timestamp t) const {
  const double t_s = t.seconds();
  OperatorState state;
  if (prompts_.empty()) {
    state.theta = hand_.configuration(options_.body == OperatorBody::kRobot ? "flat" : "point");
    state.T_world_wrist = Transform3::Identity();
    return state;
  }
  const auto it =
      std::upper_bound(prompts_.begin(), prompts_.end(), t_s,
                       [](double time, const TouchPrompt& prompt) { return time < prompt.end_s; });
  const std::size_t i =
      it == prompts_.end() ? prompts_.size() - 1 : static_cast<std::size_t>(it - prompts_.begin());
  const TouchPrompt& prompt = prompts_[i];
  const TouchPrompt& previous = prompts_[i == 0 ? 0 : i - 1];
  const int f = static_cast<int>(prompt.finger);
  // Where the wrist is with this prompt's hand and its fingertip at p_world_tip.
  const auto wristFor = [&](const TouchPrompt& p, const Vector3& p_world_tip) {
    Transform3 T = Transform3::Identity();
    T.linear() = p.R_world_wrist;
    T.translation() =
        p_world_tip -
        p.R_world_wrist * hand::fingertipPoses(hand_, p.theta)[static_cast<int>(p.finger)].translation();
    return T;
  };
  const Vector3 up = Vector3::UnitZ() * options_.hover_m;
  const double tau = std::clamp(t_s, 0.0, duration_s()) - prompt.start_s;
  const double descend_start = options_.approach_s, press_start = descend_start + options_.descend_s;
  const double press_end = press_start + options_.press_s;
  if (tau < descend_start) {
    const double u = easeInOut(tau / options_.approach_s);
    const Transform3 from = wristFor(previous, previous.p_world_aim + up),
                     to = wristFor(prompt, prompt.p_world_aim + up);
    state.theta = (1.0 - u) * previous.theta + u * prompt.theta;
    state.T_world_wrist = Transform3::Identity();
    state.T_world_wrist.linear() =
        Eigen::Quaterniond(from.linear()).slerp(u, Eigen::Quaterniond(to.linear())).toRotationMatrix();
    state.T_world_wrist.translation() = (1.0 - u) * from.translation() + u * to.translation();
  } else {
    double height = 0.0;
    if (tau < press_start) {
      height = 1.0 - easeInOut((tau - descend_start) / options_.descend_s);
    } else if (tau >= press_end) {
      height = easeInOut((tau - press_end) / options_.lift_s);
    }
    state.theta = prompt.theta;
    state.T_world_wrist = wristFor(prompt, prompt.p_world_aim + height * up);
    state.in_contact = tau >= press_start && tau < press_end;
  }
  if (state.in_contact) state.force_N[f] = options_.press_force_N;
  state.finger = prompt.finger;
  state.target_world = prompt.p_world_aim;
  // Tremor moves the wrist, not the pressed fingertip: the pad sticks to the paper.
  if (!state.in_contact) {
    const double w = 2.0 * std::numbers::pi;
    state.T_world_wrist.translation() +=
        options_.tremor_m * Vector3(std::sin(w * 9.3 * t_s + tremor_phase_[0]),
                                    std::sin(w * 10.1 * t_s + tremor_phase_[1]),
                                    std::sin(w * 8.7 * t_s + tremor_phase_[2]));
  }
  return state;
}

}  // namespace hx::sim
