// SPDX-License-Identifier: MIT
// Calibration by touch: one solve of 60 touches (the bound is 1 s on one core), with
// and without its k-fold held-out solves, beside the held-pose calibration it starts from.
#include <benchmark/benchmark.h>

#include <random>

#include "support/touch_world.h"

namespace {

using hx::calibration::calibrateByTouch;
using hx::calibration::Touch;
using hx::calibration::TouchCalibrationOptions;

// Touches as a person makes them: each lands within a millimetre or two of its dot.
std::vector<Touch> aimedTouches(hx::testing::TouchWorld& world, int count) {
  const std::vector<hx::hand::Finger> fingers(hx::hand::kAllFingers.begin(), hx::hand::kAllFingers.end());
  std::vector<Touch> touches = world.touches(count, fingers);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> aim(0.0, hx::mmToM(1.0));
  for (Touch& touch : touches) touch.target.p_world += hx::Vector3(aim(rng), aim(rng), aim(rng));
  return touches;
}

void solveTouches(benchmark::State& state, int folds) {
  hx::testing::TouchWorld world(6, 4.0);
  const std::vector<Touch> touches = aimedTouches(world, static_cast<int>(state.range(0)));
  TouchCalibrationOptions options;
  options.folds = folds;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        calibrateByTouch(world.model(), world.start(), hx::hand::defaultT_band_wrist(), touches, options));
  }
}

void touchSolve(benchmark::State& state) { solveTouches(state, 0); }
void touchSolveWithFiveFoldHeldOut(benchmark::State& state) { solveTouches(state, 5); }

// The peer: the held-pose calibration of the same glove.
void heldPoseCalibration(benchmark::State& state) {
  hx::testing::TouchWorld world(6, 4.0);
  for (auto _ : state) benchmark::DoNotOptimize(world.heldPoseCalibration());
}

BENCHMARK(touchSolve)->Arg(20)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(touchSolveWithFiveFoldHeldOut)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(heldPoseCalibration)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
