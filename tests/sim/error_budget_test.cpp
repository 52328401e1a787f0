// SPDX-License-Identifier: MIT
// The error budget: switching a source off changes only that source, and with every source
// off the pipeline gives back the true geometry.
#include "sim/error_budget.h"

#include <gtest/gtest.h>

#include "core/data_paths.h"
#include "core/units.h"

namespace hx::sim {
namespace {

TEST(ErrorBudget, EachSwitchTurnsOffItsSourceAndNothingElse) {
  const Scenario shipped = readScenario(modelFile("scenarios/circle.yaml"));
  ASSERT_GT(shipped.glove_noise_raw, 0.0);
  ASSERT_GT(shipped.hold_sd_deg, 0.0);
  ASSERT_GT(shipped.frame_latency_s, 0.0);
  const Scenario no_noise = withoutError(shipped, ErrorSource::kGloveNoise);
  EXPECT_EQ(no_noise.glove_noise_raw, 0.0);
  EXPECT_EQ(no_noise.hold_sd_deg, shipped.hold_sd_deg);
  EXPECT_EQ(withoutError(shipped, ErrorSource::kHeldPoses).hold_sd_deg, 0.0);
  const Scenario no_bones = withoutError(shipped, ErrorSource::kBoneLengths);
  EXPECT_EQ(no_bones.person.segment_sd_pct, 0.0);
  EXPECT_EQ(no_bones.person.band_offset_sd_mm, shipped.person.band_offset_sd_mm);
  const Scenario no_band = withoutError(shipped, ErrorSource::kBandOffset);
  EXPECT_EQ(no_band.person.band_offset_sd_mm, 0.0);
  EXPECT_EQ(no_band.person.band_offset_sd_deg, 0.0);
  EXPECT_EQ(no_band.person.band_slip_mm_per_min, 0.0);
  EXPECT_EQ(no_band.person.segment_sd_pct, shipped.person.segment_sd_pct);
  EXPECT_TRUE(withoutError(shipped, ErrorSource::kTracking).band_pose_from_truth);
  EXPECT_FALSE(shipped.band_pose_from_truth);
  EXPECT_EQ(withoutError(shipped, ErrorSource::kLag).frame_latency_s, 0.0);
}

// The budget before calibration by touch: the held poses alone.
TEST(ErrorBudget, WithEverySourceOffThePipelineGivesBackTheTruth) {
  Scenario scenario = readScenario(modelFile("scenarios/circle.yaml"));
  scenario.calibration.method = Scenario::Calibration::Method::kPoses;
  std::vector<std::string> titles;
  const std::vector<ErrorBudgetRun> runs = errorBudget(
      scenario, Method::kBest, 1, 10.0, [&](const std::string& title) { titles.push_back(title); });
  ASSERT_EQ(runs.size(), 2 + std::size(kErrorSources));
  EXPECT_EQ(titles.size(), runs.size());
  EXPECT_TRUE(runs.front().off.empty());
  EXPECT_EQ(runs.back().off.size(), std::size(kErrorSources));
  for (const ErrorBudgetRun& run : runs) EXPECT_GT(run.points, 100u);
  const double as_is_mm = mToMm(runs.front().truth_rms_m);
  const double none_mm = mToMm(runs.back().truth_rms_m);
  EXPECT_LT(none_mm, 2.0) << "what is left is the fingertip's contact and the pipeline's arithmetic";
  EXPECT_LT(none_mm, 0.25 * as_is_mm);
  // The realistic person's band is the largest share of this session's error.
  const auto without = [&](ErrorSource source) {
    for (const ErrorBudgetRun& run : runs) {
      if (run.off.size() == 1 && run.off.front() == source) return mToMm(run.truth_rms_m);
    }
    return -1.0;
  };
  EXPECT_LT(without(ErrorSource::kBandOffset), 0.75 * as_is_mm);
}

}  // namespace
}  // namespace hx::sim
