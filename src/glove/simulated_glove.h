// SPDX-License-Identifier: MIT
/// @file A simulated data glove: true joint angles through a realistic sensor model to raw
/// readings, and contact forces to bouncing switches. Everything is seeded.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "glove/glove_profile.h"
#include "glove/glove_sample.h"
#include "hand/hand_model.h"

namespace hx::glove {

/// The bend sensors. Defaults follow a CyberGlove's specification (PAPER-NOTES section 7):
/// under 1 degree resolution, at most 0.6 % non-linearity, 8-bit values.
struct GloveSensorModel {
  double gain_spread = 0.15;         ///< relative sd of each sensor's gain around nominal
  double offset_spread_raw = 10.0;   ///< sd of each sensor's zero, raw units
  double abduction_coupling = 0.15;  ///< apparent abduction (deg) per degree of neighbouring MCP flexion
  double nonlinearity = 0.006;       ///< mid-range bow, as a fraction of full scale
  double noise_raw = 0.5;            ///< sd per sample, raw units
  bool quantize = true;              ///< round to whole raw units and saturate at the raw range

  /// A glove that is exactly linear: no coupling, bow, noise or quantisation.
  static GloveSensorModel exactlyLinear();
};

/// The fingertip micro switches: closed above a force threshold, with contact bounce.
struct SwitchModel {
  double threshold_N = 1.0;
  double bounce_s = 0.004;  ///< after each transition the contact chatters this long
};

struct SimulatedGloveOptions {
  std::uint64_t seed = 1;
  GloveSensorModel sensors;
  SwitchModel switches;
};

class SimulatedGlove {
 public:
  SimulatedGlove(const GloveProfile& profile, const hand::HandModel& model,
                 SimulatedGloveOptions options = {});

  /// Raw readings for the true joint angles (radians, model order), with noise.
  Eigen::VectorXd read(const hand::JointVector& theta_true);
  /// The noise-free reading before quantisation: the deterministic sensor response.
  Eigen::VectorXd idealReading(const hand::JointVector& theta_true) const;
  /// One sample: readings and switch states for the fingertip contact forces (newtons).
  GloveSample sample(Timestamp time, const hand::JointVector& theta_true,
                     const std::array<double, hand::kFingerCount>& force_N);

  const GloveProfile& profile() const { return profile_; }

 private:
  const GloveProfile& profile_;
  SimulatedGloveOptions options_;
  std::mt19937_64 rng_;
  std::vector<int> joint_of_sensor_;       // -1 when a sensor drives nothing
  std::vector<std::vector<int>> coupled_;  // per sensor: coupled flexion joints
  Eigen::VectorXd gain_raw_per_rad_, zero_raw_;
  std::array<bool, hand::kFingerCount> pressed_{};
  std::array<std::optional<Timestamp>, hand::kFingerCount> changed_at_{};  // last switch transition
};

}  // namespace hx::glove
