// SPDX-License-Identifier: MIT
/// @file The simulated operator's touch routine, after the held poses: prompted "dot 7, ring
/// finger", they touch that dot of the calibration sheet with that finger, each time in a
/// fresh hand pose, and now and then touch the table beside the sheet. Their own hand (the
/// person's bones) puts the fingertip on the dot, within how well a person aims.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "explore/touch_collector.h"
#include "hand/hand_model.h"
#include "sim/operator.h"
#include "vision/calibration_sheet.h"

namespace hx::sim {

struct TouchRoutineOptions {
  int touches = 60;
  int free_touch_every = 6;    ///< every so many touches is a free one on the table
  int touches_per_finger = 3;  ///< a finger's touches in a row, before the next finger's
  /// The prompts to follow, as a live routine gives them (explore::planTouches()); empty: drawn
  /// from the seed with the three values above.
  std::vector<explore::TouchPromptPlan> plan;
  double approach_s = 0.5;   ///< from the last touch to above the next one, the hand reshaping
  double descend_s = 0.12;   ///< down onto it
  double press_s = 0.3;      ///< held, pressing
  double lift_s = 0.1;       ///< and up again
  double hover_m = 0.03;     ///< above the page between touches
  double aim_sd_m = 0.0007;  ///< how far from a dot's centre a person's fingertip lands, per axis
  double tremor_m = 0.0002;  ///< wrist tremor amplitude (8-12 Hz)
  double press_force_N = 3.0;
  /// A person touches in a person's poses; a robot's arm in its pointing shape, its finger bent
  /// by a random amount (robotPointingPose()).
  OperatorBody body = OperatorBody::kPerson;
};

/// One prompt as the operator carries it out (the truth of the routine).
struct TouchPrompt {
  hand::Finger finger = hand::Finger::kIndex;
  int dot = -1;                           ///< the sheet's dot, from 1; -1 for a free touch on the table
  Vector3 p_world_aim = Vector3::Zero();  ///< where the fingertip really lands
  hand::JointVector theta;                ///< the person's joints while touching
  Matrix3 R_world_wrist = Matrix3::Identity();
  double start_s = 0.0, press_start_s = 0.0, press_end_s = 0.0, end_s = 0.0;
};

class TouchingOperator {
 public:
  /// Plans the routine for the person's hand `hand` (their bones) and the sheet lying at
  /// `T_world_sheet` on the table (z = 0 of the world), drawing the poses from `seed`. With
  /// `band_in_view`, the operator keeps the band where the cameras see it while pressing (the
  /// window shows when it is lost): a pose whose wrist pose fails it is not taken.
  TouchingOperator(const hand::HandModel& hand, const vision::CalibrationSheet& sheet,
                   const Transform3& T_world_sheet, const TouchRoutineOptions& options, std::uint64_t seed,
                   const std::function<bool(const Transform3& T_world_wrist)>& band_in_view = {});

  const std::vector<TouchPrompt>& prompts() const { return prompts_; }
  double duration_s() const { return prompts_.empty() ? 0.0 : prompts_.back().end_s; }
  /// The operator at time t since the start of the routine.
  OperatorState at(Timestamp t) const;
  Transform3 wristAt(Timestamp t) const { return at(t).T_world_wrist; }
  /// Whether a camera frame at t can matter: from `lead_s` before a press to just after it.
  /// Between touches no contact registers, so the simulator need not render those frames.
  bool nearPress(double t_s, double lead_s) const;

 private:
  const hand::HandModel& hand_;
  TouchRoutineOptions options_;
  std::vector<TouchPrompt> prompts_;
  double tremor_phase_[3]{};
};

}  // namespace hx::sim
