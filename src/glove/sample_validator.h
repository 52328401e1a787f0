// SPDX-License-Identifier: MIT
/// @file Flags bad glove samples before they are used: NaN, out of range, a stuck sensor and
/// an impossible jump. A flagged sensor invalidates the joints it drives, and no fingertip
/// position is computed from an invalid joint.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

#include "glove/glove_profile.h"
#include "glove/glove_sample.h"
#include "hand/hand_model.h"

namespace hx::glove {

enum class SensorFault : std::uint8_t { kNone = 0, kNotANumber, kOutOfRange, kStuck, kJump };
const char* faultName(SensorFault fault);

struct SampleValidatorOptions {
  /// A sensor that reads exactly the same for this long while another sensor moves by more
  /// than `stuck_motion_raw` is stuck.
  double stuck_seconds = 2.0;
  double stuck_motion_raw = 8.0;
  /// The largest change per second a real joint can make, as a fraction of the raw range
  /// (a finger flexes its full range in no less than about 50 ms).
  double max_range_per_second = 20.0;
};

struct ValidatedSample {
  std::vector<SensorFault> sensor_faults;                  ///< per sensor
  std::vector<bool> joint_valid;                           ///< per joint of the hand model
  std::array<bool, hand::kFingerCount> fingertip_valid{};  ///< all joints on the finger's chain valid
  bool allValid() const;
};

/// Counts of each fault, for the status line and the session report.
struct FaultCounts {
  std::int64_t samples = 0;
  std::int64_t not_a_number = 0, out_of_range = 0, stuck = 0, jump = 0;
  std::int64_t samples_with_faults = 0;
};

/// Keeps the short history that stuck and jump detection need; one per glove stream.
class SampleValidator {
 public:
  SampleValidator(const GloveProfile& profile, const hand::HandModel& model,
                  SampleValidatorOptions options = {});

  /// @throws std::invalid_argument when the sample has the wrong number of sensors.
  ValidatedSample validate(const GloveSample& sample);
  const FaultCounts& counts() const { return counts_; }
  /// Forgets the history, e.g. after the glove reconnects.
  void reset();

 private:
  const GloveProfile& profile_;
  SampleValidatorOptions options_;
  std::vector<std::vector<int>> joints_of_finger_;  // per finger: joints on the chain to its tip
  Eigen::VectorXd last_raw_;                        // per sensor: the last plausible reading
  std::vector<Timestamp> last_valid_time_;          // and when it came
  std::vector<Timestamp> unchanged_since_;
  Eigen::VectorXd unchanged_value_;
  Eigen::VectorXd motion_since_unchanged_;
  FaultCounts counts_;
};

/// The joints on the chain from the root to `frame`, in model order.
std::vector<int> jointsOnChain(const hand::HandModel& model, int frame);

}  // namespace hx::glove
