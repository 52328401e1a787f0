// SPDX-License-Identifier: MIT
#include "glove/glove_source.h"

#include <cmath>

#include "core/error.h"

namespace hx::glove {

SimulatedGloveSource::SimulatedGloveSource(const GloveProfile& profile, const hand::HandModel& model,
                                           SimulatedGloveOptions options, MotionScript script, double rate_hz,
                                           Duration duration)
    : glove_(profile, model, options), script_(std::move(script)), duration_(duration) {
  if (!(rate_hz > 0.0 && rate_hz <= 100000.0)) {
    throwInvalidArgument("hx::glove::SimulatedGloveSource()",
                         "expected a rate of 0 to 100 kHz, got " + std::to_string(rate_hz));
  }
  period_ = Duration(static_cast<Duration::rep>(std::llround(1e9 / rate_hz)));
}

std::optional<GloveSample> SimulatedGloveSource::next(Duration /*timeout*/) {
  if (finished()) return std::nullopt;
  const HandMotion motion = script_(next_time_);
  GloveSample sample = glove_.sample(next_time_, motion.theta, motion.force_N);
  next_time_ = next_time_ + period_;
  ++counters_.samples;
  return sample;
}

std::string SimulatedGloveSource::description() const {
  return "simulated " + glove_.profile().name() + " glove at " +
         std::to_string(static_cast<int>(std::lround(1.0 / toSeconds(period_)))) + " Hz";
}

}  // namespace hx::glove
