// SPDX-License-Identifier: MIT
#include "glove/sample_validator.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace hx::glove {

const char* faultName(SensorFault fault) {
  switch (fault) {
    case SensorFault::kNone:
      return "ok";
    case SensorFault::kNotANumber:
      return "not a number";
    case SensorFault::kOutOfRange:
      return "out of range";
    case SensorFault::kStuck:
      return "stuck";
    case SensorFault::kJump:
      return "impossible jump";
  }
  return "unknown";
}

bool ValidatedSample::allValid() const {
  for (SensorFault fault : sensor_faults) {
    if (fault != SensorFault::kNone) return false;
  }
  return true;
}

std::vector<int> jointsOnChain(const hand::HandModel& model, int frame) {
  std::vector<int> joints;
  for (int current = frame; current >= 0; current = model.frames()[current].parent) {
    if (model.frames()[current].joint >= 0) joints.push_back(model.frames()[current].joint);
  }
  return {joints.rbegin(), joints.rend()};
}

SampleValidator::SampleValidator(const GloveProfile& profile, const hand::HandModel& model,
                                 SampleValidatorOptions options)
    : profile_(profile), options_(options) {
  if (static_cast<int>(profile.jointSources().size()) != model.dof()) {
    throwInvalidArgument(
        "hx::glove::SampleValidator()",
        "the profile '" + profile.name() + "' is bound to a model of " +
            std::to_string(profile.jointSources().size()) + " joints, " +
            expectedGot(std::to_string(model.dof()), std::to_string(profile.jointSources().size())));
  }
  for (hand::Finger finger : hand::kAllFingers)
    joints_of_finger_.push_back(jointsOnChain(model, model.fingertipFrame(finger)));
  reset();
}

void SampleValidator::reset() {
  const int n = profile_.sensorCount();
  last_raw_ = Eigen::VectorXd::Constant(n, std::nan(""));
  last_valid_time_.assign(n, Timestamp());
  unchanged_since_.assign(n, Timestamp());
  unchanged_value_ = Eigen::VectorXd::Constant(n, std::nan(""));
  motion_since_unchanged_ = Eigen::VectorXd::Zero(n);
}

ValidatedSample SampleValidator::validate(const GloveSample& sample) {
  const int n = profile_.sensorCount();
  if (sample.raw.size() != n) {
    throwInvalidArgument("hx::glove::SampleValidator::validate()",
                         expectedGot(std::to_string(n) + " sensor values for '" + profile_.name() + "'",
                                     std::to_string(sample.raw.size())));
  }
  ValidatedSample result;
  result.sensor_faults.assign(n, SensorFault::kNone);

  // Motion of the whole glove since the last sample, for stuck detection.
  double largest_step = 0.0;
  for (int s = 0; s < n; ++s) {
    const double x = sample.raw[s];
    if (std::isfinite(x) && std::isfinite(last_raw_[s]))
      largest_step = std::max(largest_step, std::abs(x - last_raw_[s]));
  }
  for (int s = 0; s < n; ++s) {
    const SensorSpec& spec = profile_.sensors()[s];
    const double x = sample.raw[s];
    SensorFault& fault = result.sensor_faults[s];
    if (std::isnan(x)) {
      fault = SensorFault::kNotANumber;
    } else if (!(x >= spec.raw_min && x <= spec.raw_max)) {
      fault = SensorFault::kOutOfRange;
    } else if (std::isfinite(last_raw_[s]) &&
               std::abs(x - last_raw_[s]) >
                   options_.max_range_per_second * (spec.raw_max - spec.raw_min) *
                       std::max(1e-3, toSeconds(sample.time - last_valid_time_[s]))) {
      fault = SensorFault::kJump;
    } else {
      if (x != unchanged_value_[s]) {
        unchanged_value_[s] = x;
        unchanged_since_[s] = sample.time;
        motion_since_unchanged_[s] = 0.0;
      } else {
        motion_since_unchanged_[s] += largest_step;
        if (profile_.kind() == SensorKind::kBendSensors &&
            toSeconds(sample.time - unchanged_since_[s]) >= options_.stuck_seconds &&
            motion_since_unchanged_[s] > options_.stuck_motion_raw) {
          fault = SensorFault::kStuck;
        }
      }
      // Only plausible readings become the reference for the next jump check.
      last_raw_[s] = x;
      last_valid_time_[s] = sample.time;
    }
  }

  const int dof = static_cast<int>(profile_.jointSources().size());
  result.joint_valid.assign(dof, true);
  for (int j = 0; j < dof; ++j) {
    for (int sensor : profile_.sensorsOfJoint(j)) {
      if (result.sensor_faults[sensor] != SensorFault::kNone) result.joint_valid[j] = false;
    }
  }
  for (int f = 0; f < hand::kFingerCount; ++f) {
    result.fingertip_valid[f] = true;
    for (int joint : joints_of_finger_[f])
      result.fingertip_valid[f] = result.fingertip_valid[f] && result.joint_valid[joint];
  }

  ++counts_.samples;
  bool any = false;
  for (SensorFault fault : result.sensor_faults) {
    any = any || fault != SensorFault::kNone;
    counts_.not_a_number += fault == SensorFault::kNotANumber;
    counts_.out_of_range += fault == SensorFault::kOutOfRange;
    counts_.stuck += fault == SensorFault::kStuck;
    counts_.jump += fault == SensorFault::kJump;
  }
  counts_.samples_with_faults += any;
  return result;
}

}  // namespace hx::glove
