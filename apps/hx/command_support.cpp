// SPDX-License-Identifier: MIT
#include "command_support.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <unistd.h>

#include "core/data_paths.h"
#include "core/error.h"
#include "core/units.h"
#include "glove/byte_stream.h"
#include "glove/csv_glove.h"
#include "glove/glove_protocols.h"
#include "hand/urdf_hand.h"

namespace hx::cli {

inventor::LoadedHand loadHand(const std::string& file) {
  return inventor::loadHandModel(file.empty() ? modelFile("hand/hand.iv") : std::filesystem::path(file));
}

namespace {

// The simulated operator moving through the model's poses, 1.5 s each, blending smoothly
// over the last half second; or holding one pose with tremor.
glove::MotionScript poseScript(const hand::HandModel& model, const std::string& only_pose,
                               std::uint64_t seed) {
  std::vector<hand::JointVector> poses;
  if (!only_pose.empty()) {
    poses.push_back(model.configuration(only_pose));
  } else {
    for (const auto& [name, theta] : model.configurations()) poses.push_back(theta);
  }
  auto rng = std::make_shared<std::mt19937_64>(seed);
  return [poses, rng](Timestamp t) {
    constexpr double kHold = 1.5, kBlend = 0.5;
    const double s = t.seconds() / kHold;
    const auto index = static_cast<std::size_t>(std::floor(s));
    const double within = (s - std::floor(s)) * kHold;
    const hand::JointVector& from = poses[index % poses.size()];
    const hand::JointVector& to = poses[(index + 1) % poses.size()];
    const double u = std::clamp((within - (kHold - kBlend)) / kBlend, 0.0, 1.0);
    const double blend = u * u * (3.0 - 2.0 * u);
    glove::HandMotion motion{(1.0 - blend) * from + blend * to, {}};
    std::normal_distribution<double> tremor(0.0, degToRad(0.3));
    for (int j = 0; j < motion.theta.size(); ++j) motion.theta[j] += tremor(*rng);
    return motion;
  };
}

}  // namespace

std::unique_ptr<glove::GloveSource> openGloveSource(const std::string& spec,
                                                    const glove::GloveProfile& profile,
                                                    const hand::HandModel& model, std::uint64_t seed,
                                                    double seconds, const SessionClock& clock) {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? std::string() : spec.substr(colon + 1);
  const Duration duration(static_cast<Duration::rep>(std::llround(seconds * 1e9)));
  if (kind == "sim") {
    glove::SimulatedGloveOptions options;
    options.seed = seed;
    return std::make_unique<glove::SimulatedGloveSource>(profile, model, options,
                                                         poseScript(model, rest, seed + 1), 100.0, duration);
  }
  return glove::openGloveDevice(spec, profile, clock);  // names the other specs when it is none
}

ProgressLine::ProgressLine() : terminal_(isatty(STDERR_FILENO) == 1) {}

void ProgressLine::show(const std::string& text, double fraction) {
  if (terminal_) {
    std::cerr << "\r" << text << "\033[K" << std::flush;  // and clear what a longer line left
    shown_ = true;
    return;
  }
  const int quarter = fraction < 0.0 ? -1 : static_cast<int>(std::floor(std::min(1.0, fraction) * 4.0));
  const bool due = fraction < 0.0 ? updates_ % 10 == 0 : quarter != last_quarter_;
  ++updates_;
  if (!due) return;
  last_quarter_ = quarter;
  std::cerr << text << "\n" << std::flush;
}

void ProgressLine::finish() {
  if (terminal_ && shown_) std::cerr << "\n";
  shown_ = false;
}

}  // namespace hx::cli
