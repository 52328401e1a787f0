// SPDX-License-Identifier: MIT
/// @file One reading of a data glove: raw bend sensor values and the fingertip switches.
#pragma once

#include <Eigen/Core>

#include <array>
#include <optional>

#include "core/clock.h"
#include "hand/hand_model.h"

namespace hx::glove {

struct GloveSample {
  Timestamp time;
  /// Raw sensor values in the profile's sensor order; NaN where a value is missing.
  Eigen::VectorXd raw;
  /// Per finger: the switch state, or nothing when that finger has no switch.
  std::array<std::optional<bool>, hand::kFingerCount> contact;
};

}  // namespace hx::glove
