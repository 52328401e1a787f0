// SPDX-License-Identifier: MIT
/// @file The simulated operator taking the glove calibration poses, and natural hand poses
/// for testing a calibration on poses it has not seen.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "glove/calibration.h"
#include "glove/simulated_glove.h"
#include "hand/hand_model.h"

namespace hx::sim {

struct PoseHoldOptions {
  /// How far a person's "flat hand" or "fist" lies from the model's, per joint and hold (sd).
  double hold_sd_deg = 4.0;
  /// Physiological tremor while holding, per sample (sd).
  double tremor_sd_deg = 0.3;
  double duration_s = 1.0;
  double rate_hz = 100.0;
};

/// Samples of the operator holding the model pose `pose` (one hold), through `glove`.
/// @throws std::invalid_argument when the model has no such pose.
glove::PoseRecording simulatePoseHold(glove::SimulatedGlove& glove, const hand::HandModel& model,
                                      const std::string& pose, const PoseHoldOptions& options,
                                      std::mt19937_64& rng);

/// The operator holding every configuration of the model in turn (the calibration poses),
/// each through `simulatePoseHold()`, drawing from `rng` in that order.
std::vector<glove::PoseRecording> simulateHeldPoses(glove::SimulatedGlove& glove,
                                                    const hand::HandModel& model,
                                                    const PoseHoldOptions& options, std::mt19937_64& rng);

/// A natural hand pose: a random blend of the model's named poses with a few degrees of
/// individual variation, within the joint limits.
hand::JointVector randomNaturalPose(const hand::HandModel& model, std::mt19937_64& rng);

}  // namespace hx::sim
