// SPDX-License-Identifier: MIT
// A simulated exploration through the whole pipeline, against the simulator's truth.
#include "sim/simulated_exploration.h"

#include <Eigen/Cholesky>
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

// What each contact claims of its own error holds: over a session on a calibration by touch,
// the 95 % ellipsoid of a contact's covariance holds its true fingertip (kept by the simulator
// from the operator's own hand and band) for 90 to 98 % of the contacts, both as the session
// goes and once the closing touches have computed them again.
TEST(SimulatedExploration, EachContactsCovarianceHoldsItsTrueErrorAsOftenAsItClaims) {
  for (const char* name : {"circle", "grid"}) {
    Scenario scenario = readScenario(modelFile(std::string("scenarios/") + name + ".yaml"));
    scenario.duration_s = 20.0;
    SimulatedExploration exploration(scenario, Method::kBest, 1);
    while (exploration.step()) {
    }
    for (const char* when : {"as it went", "closed"}) {
      if (std::string(when) == "closed") {
        exploration.close();
        ASSERT_GT(exploration.closing().touches, 0) << name;
      }
      const std::vector<explore::ContactPoint>& contacts = exploration.session().contacts();
      const std::vector<Vector3>& truth = exploration.truth()->contact_fingertips;
      ASSERT_EQ(truth.size(), contacts.size()) << name;
      ASSERT_GT(contacts.size(), 1000u) << name;
      std::size_t inside = 0;
      for (std::size_t i = 0; i < contacts.size(); ++i) {
        ASSERT_TRUE(contacts[i].covariance_complete) << name << " contact " << i;
        const Vector3 error = contacts[i].p_world - truth[i];
        if (error.dot(contacts[i].covariance.ldlt().solve(error)) <= kChiSquare3Dof95) ++inside;
      }
      const double share = static_cast<double>(inside) / static_cast<double>(contacts.size());
      // The report's figure (report.json's truth.contact_covariance) is counted the same way.
      const std::optional<explore::CovarianceHonesty> reported =
          explore::summarize(exploration).simulation->contact_covariance;
      ASSERT_TRUE(reported) << name;
      EXPECT_EQ(reported->measured, static_cast<long long>(contacts.size())) << name;
      EXPECT_DOUBLE_EQ(reported->inside_95, share) << name;
      EXPECT_GE(share, 0.90) << name << ", " << when << ": the covariances claim too little";
      EXPECT_LE(share, 0.98) << name << ", " << when << ": the covariances claim too much";
    }
  }
}

// A band that creeps fast on the wrist: the calibration before exploring sees a minute of its
// creep, the closing touches after it see the rest. Solved again from both, the contacts come
// nearer the truth; none is lost, and a scenario without closing touches is left as it was.
TEST(SimulatedExploration, ClosingTouchesSeeTheBandsCreepFromBothEnds) {
  Scenario scenario = readScenario(modelFile("scenarios/grid.yaml"));
  scenario.duration_s = 40.0;
  scenario.person.band_slip_mm_per_min = 4.0;
  for (const int closing : {0, 12}) {
    scenario.calibration.closing_touches = closing;
    SimulatedExploration exploration(scenario, Method::kBest, 2);
    while (exploration.step()) {
    }
    const explore::ExplorationSummary before = explore::summarize(exploration);
    const std::vector<explore::ContactPoint> contacts = exploration.session().contacts();
    exploration.close();
    const explore::ExplorationSummary after = explore::summarize(exploration);
    ASSERT_EQ(exploration.session().contacts().size(), contacts.size());
    if (closing == 0) {
      EXPECT_EQ(exploration.closing().touches, 0);
      EXPECT_FALSE(exploration.session().closedAt());
      EXPECT_EQ(exploration.session().contacts().front().p_world, contacts.front().p_world);
      continue;
    }
    EXPECT_GE(exploration.closing().touches, 10) << "of 12 prompted";
    EXPECT_TRUE(exploration.closing().refused.empty()) << exploration.closing().refused;
    ASSERT_TRUE(exploration.session().closedAt());
    EXPECT_GT(*exploration.session().closedAt(), contacts.back().time) << "the last touch is after exploring";
    EXPECT_EQ(exploration.handCalibration()->touches,
              before.touch_calibration->touches + exploration.closing().touches);
    const double before_mm = mToMm(before.simulation->truth.rms_m);
    const double after_mm = mToMm(after.simulation->truth.rms_m);
    EXPECT_LT(after_mm, 0.8 * before_mm)
        << "before closing " << before_mm << " mm, after " << after_mm << " mm";
    exploration.close();  // once only
    EXPECT_DOUBLE_EQ(mToMm(explore::summarize(exploration).simulation->truth.rms_m), after_mm);
  }
}

// A candle-lit room seen by cameras balanced for daylight: the band's colours no longer match
// and cannot be learned either, no touch registers, and the calibration by touch says that the
// band was lost, which is what to mend, not only that touches were too few.
TEST(SimulatedExploration, ATouchCalibrationThatLosesTheBandSaysSo) {
  Scenario scenario = readScenario(modelFile("scenarios/circle.yaml"));
  // A candle's light in cameras balanced for daylight: too far for the colours to be learned
  // (colour_learning.h tries lights down to 2700 K).
  scenario.light_k = 1200.0;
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
