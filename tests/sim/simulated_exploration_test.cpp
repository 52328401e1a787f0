// SPDX-License-Identifier: MIT
// A simulated exploration through the whole pipeline, against the simulator's truth.
#include "sim/simulated_exploration.h"

#include <gtest/gtest.h>

#include "core/data_paths.h"
#include "core/units.h"
#include "explore/exploration_summary.h"

namespace hx::sim {
namespace {

TEST(SimulatedExploration, TracesTheCircleThroughTheWholePipeline) {
  Scenario scenario = readScenario(modelFile("scenarios/circle.yaml"));
  scenario.duration_s = 4.0;
  SimulatedExploration exploration(scenario, Method::kBest);
  while (exploration.step()) {
  }
  const explore::ExplorationSummary summary = explore::summarize(exploration);
  EXPECT_GT(summary.points, 300u);
  EXPECT_EQ(summary.counters.frames_lost, 0);
  ASSERT_TRUE(summary.simulation);
  ASSERT_TRUE(summary.simulation->position_rms_mm);
  EXPECT_LT(*summary.simulation->position_rms_mm, 1.5);
  EXPECT_LT(mToMm(summary.simulation->truth.rms_m), 25.0);
  ASSERT_TRUE(summary.simulation->joint_rms_deg);
  EXPECT_GT(*summary.simulation->joint_rms_deg, 0.0);
  EXPECT_EQ(summary.counters.rejected_lost_band + summary.counters.rejected_stale_pose +
                summary.counters.rejected_invalid_joint,
            0);
  EXPECT_TRUE(summary.plane.valid);
  const PointCloud cloud = exploration.cloud();
  EXPECT_EQ(cloud.size(), summary.points);
  EXPECT_EQ(cloud.scalars.at("truth_error_mm").size(), cloud.size());
}

// A tungsten room seen by cameras balanced for daylight: the band's fixed colours no longer
// match, no touch registers, and the calibration by touch says that the band was lost, which
// is what to mend, not only that touches were too few.
TEST(SimulatedExploration, ATouchCalibrationThatLosesTheBandSaysSo) {
  Scenario scenario = readScenario(modelFile("scenarios/circle.yaml"));
  scenario.light_k = 2700.0;
  scenario.white_balance_k = 6500.0;
  scenario.calibration.touches = 12;
  try {
    SimulatedExploration exploration(scenario, Method::kBest);
    ADD_FAILURE() << "calibrated by touch with the band lost";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("touches"), std::string::npos) << message;
    EXPECT_NE(message.find("the band was tracked in only"), std::string::npos) << message;
    EXPECT_NE(message.find("light_k"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace hx::sim
