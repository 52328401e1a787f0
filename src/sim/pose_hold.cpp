// SPDX-License-Identifier: MIT
#include "sim/pose_hold.h"

#include <cmath>

#include "core/units.h"

namespace hx::sim {

glove::PoseRecording simulatePoseHold(glove::SimulatedGlove& glove, const hand::HandModel& model,
                                      const std::string& pose, const PoseHoldOptions& options,
                                      std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  hand::JointVector held = model.configuration(pose);
  for (int j = 0; j < held.size(); ++j) held[j] += degToRad(options.hold_sd_deg) * normal(rng);
  held = model.clampToLimits(held);
  glove::PoseRecording recording{pose, {}};
  const int samples = std::max(1, static_cast<int>(std::lround(options.duration_s * options.rate_hz)));
  for (int i = 0; i < samples; ++i) {
    hand::JointVector theta = held;
    for (int j = 0; j < theta.size(); ++j) theta[j] += degToRad(options.tremor_sd_deg) * normal(rng);
    recording.raw.push_back(glove.read(theta));
  }
  return recording;
}

std::vector<glove::PoseRecording> simulateHeldPoses(glove::SimulatedGlove& glove,
                                                    const hand::HandModel& model,
                                                    const PoseHoldOptions& options, std::mt19937_64& rng) {
  std::vector<glove::PoseRecording> recordings;
  for (const auto& [pose, theta] : model.configurations()) {
    recordings.push_back(simulatePoseHold(glove, model, pose, options, rng));
  }
  return recordings;
}

hand::JointVector randomNaturalPose(const hand::HandModel& model, std::mt19937_64& rng) {
  std::gamma_distribution<double> gamma(1.0, 1.0);  // Dirichlet weights over the named poses
  std::normal_distribution<double> normal;
  hand::JointVector theta = hand::JointVector::Zero(model.dof());
  double total = 0.0;
  for (const auto& [name, pose] : model.configurations()) {
    const double weight = gamma(rng);
    theta += weight * pose;
    total += weight;
  }
  theta /= total;
  for (int j = 0; j < theta.size(); ++j) theta[j] += degToRad(5.0) * normal(rng);
  return model.clampToLimits(theta);
}

}  // namespace hx::sim
