// SPDX-License-Identifier: MIT
#include "glove/simulated_glove.h"

#include <cmath>

#include "core/error.h"

namespace hx::glove {

GloveSensorModel GloveSensorModel::exactlyLinear() {
  GloveSensorModel model;
  model.abduction_coupling = 0.0;
  model.nonlinearity = 0.0;
  model.noise_raw = 0.0;
  model.quantize = false;
  return model;
}

SimulatedGlove::SimulatedGlove(const GloveProfile& profile, const hand::HandModel& model,
                               SimulatedGloveOptions options)
    : profile_(profile), options_(options), rng_(options.seed) {
  const int n = profile.sensorCount();
  joint_of_sensor_.assign(n, -1);
  coupled_.assign(n, {});
  gain_raw_per_rad_ = Eigen::VectorXd::Zero(n);
  zero_raw_ = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < model.dof(); ++j) {
    const JointSource& source = profile.jointSources()[j];
    if (source.kind == JointSource::Kind::kSensor) {
      joint_of_sensor_[source.sensor] = j;
      coupled_[source.sensor] = coupledFlexionJoints(model, j);
    }
  }
  std::normal_distribution<double> normal;
  for (int s = 0; s < n; ++s) {
    const SensorSpec& spec = profile.sensors()[s];
    const double range = spec.raw_max - spec.raw_min;
    const int j = joint_of_sensor_[s];
    const double lower = j >= 0 ? model.joints()[j].lower_rad : 0.0;
    const double span = j >= 0 ? std::max(0.1, model.joints()[j].upper_rad - lower) : 1.0;
    // The joint's range covers about 70 % of the sensor's raw range, starting at 15 %.
    gain_raw_per_rad_[s] = 0.7 * range / span * (1.0 + options_.sensors.gain_spread * normal(rng_));
    zero_raw_[s] = spec.raw_min + 0.15 * range - gain_raw_per_rad_[s] * lower +
                   options_.sensors.offset_spread_raw * normal(rng_);
  }
}

Eigen::VectorXd SimulatedGlove::idealReading(const hand::JointVector& theta_true) const {
  if (theta_true.size() != static_cast<Eigen::Index>(profile_.jointSources().size())) {
    throwInvalidArgument("hx::glove::SimulatedGlove::idealReading()",
                         expectedGot(std::to_string(profile_.jointSources().size()) + " joint angles",
                                     std::to_string(theta_true.size())));
  }
  const int n = profile_.sensorCount();
  Eigen::VectorXd raw(n);
  for (int s = 0; s < n; ++s) {
    const SensorSpec& spec = profile_.sensors()[s];
    const int j = joint_of_sensor_[s];
    double angle = j >= 0 ? theta_true[j] : 0.0;
    if (!coupled_[s].empty()) {
      double flexion = 0.0;
      for (int f : coupled_[s]) flexion += theta_true[f];
      angle += options_.sensors.abduction_coupling * flexion / static_cast<double>(coupled_[s].size());
    }
    double x = zero_raw_[s] + gain_raw_per_rad_[s] * angle;
    const double range = spec.raw_max - spec.raw_min;
    const double u = (x - spec.raw_min) / range;
    x += options_.sensors.nonlinearity * range * 4.0 * u * (1.0 - u);
    raw[s] = x;
  }
  return raw;
}

Eigen::VectorXd SimulatedGlove::read(const hand::JointVector& theta_true) {
  Eigen::VectorXd raw = idealReading(theta_true);
  std::normal_distribution<double> normal;
  for (int s = 0; s < raw.size(); ++s) {
    if (options_.sensors.noise_raw > 0.0) raw[s] += options_.sensors.noise_raw * normal(rng_);
    if (options_.sensors.quantize) {
      const SensorSpec& spec = profile_.sensors()[s];
      raw[s] = std::clamp(std::round(raw[s]), spec.raw_min, spec.raw_max);
    }
  }
  return raw;
}

GloveSample SimulatedGlove::sample(Timestamp time, const hand::JointVector& theta_true,
                                   const std::array<double, hand::kFingerCount>& force_N) {
  GloveSample sample{time, read(theta_true), {}};
  std::bernoulli_distribution coin(0.5);
  for (int f = 0; f < hand::kFingerCount; ++f) {
    if (!profile_.switchChannels()[f]) continue;
    const bool pressed = force_N[f] > options_.switches.threshold_N;
    if (pressed != pressed_[f]) {
      pressed_[f] = pressed;
      changed_at_[f] = time;
    }
    const bool bouncing = changed_at_[f] && toSeconds(time - *changed_at_[f]) < options_.switches.bounce_s;
    sample.contact[f] = bouncing ? coin(rng_) : pressed;
  }
  return sample;
}

}  // namespace hx::glove
