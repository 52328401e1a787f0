// SPDX-License-Identifier: MIT
/// @file Every glove behind one interface that yields timestamped samples: simulated,
/// recorded (CSV), the CyberGlove serial protocol and a plain ASCII protocol for DIY gloves.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "core/clock.h"
#include "glove/glove_profile.h"
#include "glove/glove_sample.h"
#include "glove/simulated_glove.h"

namespace hx::glove {

/// Counters every source keeps, for the status line and the session report.
struct SourceCounters {
  long long samples = 0;
  long long malformed = 0;    ///< records or lines that could not be parsed, dropped
  long long resyncs = 0;      ///< times the byte stream was searched for the next record
  long long disconnects = 0;  ///< times a live device went away (and was reopened)
  long long refused = 0;      ///< datagrams from a sender that was not named, dropped
  std::string last_problem;   ///< why the last malformed record was dropped, when known
};

class GloveSource {
 public:
  virtual ~GloveSource() = default;
  /// The next sample; nothing when none arrived within `timeout` (live sources) or at the end
  /// of the stream (finished() then says so). Never throws for bad data in the stream: that
  /// is counted and dropped.
  virtual std::optional<GloveSample> next(Duration timeout) = 0;
  /// True once a finite source (a file, a simulation of fixed length) has no more samples.
  virtual bool finished() const = 0;
  virtual const GloveProfile& profile() const = 0;
  virtual std::string description() const = 0;
  virtual const SourceCounters& counters() const = 0;
};

/// What the simulated hand does at each moment: true joint angles and fingertip forces.
struct HandMotion {
  hand::JointVector theta;
  std::array<double, hand::kFingerCount> force_N{};
};
using MotionScript = std::function<HandMotion(Timestamp)>;

/// The simulated glove sampled at a fixed rate along a motion script, for `duration`.
class SimulatedGloveSource final : public GloveSource {
 public:
  SimulatedGloveSource(const GloveProfile& profile, const hand::HandModel& model,
                       SimulatedGloveOptions options, MotionScript script, double rate_hz, Duration duration);
  std::optional<GloveSample> next(Duration timeout) override;
  bool finished() const override { return next_time_ > Timestamp(duration_); }
  const GloveProfile& profile() const override { return glove_.profile(); }
  std::string description() const override;
  const SourceCounters& counters() const override { return counters_; }

 private:
  SimulatedGlove glove_;
  MotionScript script_;
  Duration period_;
  Duration duration_;
  Timestamp next_time_;
  SourceCounters counters_;
};

}  // namespace hx::glove
