// SPDX-License-Identifier: MIT
// Where to touch next: with nothing touched the guide says so; with one patch touched it says
// the rest is unknown; a guided person is never sent where the hand cannot reach; and the
// touched surface comes closer to the true one touch by touch.
#include "explore/touch_guide.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "core/data_paths.h"
#include "core/units.h"
#include "explore/surface_progress.h"
#include "sim/simulated_exploration.h"

namespace hx::explore {
namespace {

sim::Scenario guided(const std::string& name) {
  sim::Scenario scenario = sim::readScenario(modelFile("scenarios/" + name + ".yaml"));
  scenario.strategy = sim::Scenario::Strategy::kGuided;
  return scenario;
}

HandReach reachOf(const sim::SimulatedExploration& exploration) {
  return {exploration.pipeline().rig(), exploration.pipeline().T_world_left()};
}

// The way the hand comes in: of the turns from where the surface faces that keep the forearm
// out of both cameras' line of sight to the band, the one with the band furthest inside both
// images; a turn that brings it less than 20 px further in is not worth making. Checked over a
// ball's upper half, seen by the mug scenario's rig.
TEST(HandReach, ComesInTheWayThatKeepsTheBandFurthestInsideBothImages) {
  const sim::Scenario scenario = sim::readScenario(modelFile("scenarios/mug.yaml"));
  const HandReach reach{vision::makeParallelRig(scenario.baseline_m, scenario.focal_px),
                        scenario.T_world_left()};
  const Vector3 left_world = reach.T_world_left.translation();
  const Vector3 right_world = reach.T_world_left * reach.rig.T_right_left.inverse().translation();
  const auto hidden = [&](const Vector3& p_world, const Vector3& from) {
    const Vector3 p_wrist = reach.wristFor(p_world, from);
    const Vector3 forearm = (p_wrist - p_world).normalized();
    const double hides = std::cos(degToRad(reach.forearm_hides_deg));
    return (left_world - p_wrist).normalized().dot(forearm) > hides ||
           (right_world - p_wrist).normalized().dot(forearm) > hides;
  };
  int turned = 0, none = 0;
  for (int ring = 0; ring <= 4; ++ring) {
    for (int k = 0; k < 12; ++k) {
      const double elevation = degToRad(80.0 - 20.0 * ring), azimuth = degToRad(30.0 * k);
      const Vector3 normal(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                           std::sin(elevation));
      const Vector3 p_world = Vector3(0.0, 0.0, 0.05) + 0.04 * normal;
      const Vector3 facing = Vector3(normal.x(), normal.y(), 0.0).normalized();
      const std::optional<Vector3> from = reach.approachFrom(p_world, normal);
      double best_inside_px = -std::numeric_limits<double>::infinity();
      std::optional<double> facing_inside_px;
      for (int turn_deg = -90; turn_deg <= 90; turn_deg += 30) {
        const Vector3 way = Eigen::AngleAxisd(degToRad(turn_deg), Vector3::UnitZ()) * facing;
        if (hidden(p_world, way)) continue;
        const double inside_px = reach.wristInsidePx(reach.wristFor(p_world, way));
        best_inside_px = std::max(best_inside_px, inside_px);
        if (turn_deg == 0) facing_inside_px = inside_px;
      }
      if (!from) {
        ++none;
        EXPECT_EQ(best_inside_px, -std::numeric_limits<double>::infinity()) << "a way in was passed over";
        continue;
      }
      ASSERT_NEAR(from->norm(), 1.0, 1e-12);
      EXPECT_NEAR(from->z(), 0.0, 1e-12);
      EXPECT_FALSE(hidden(p_world, *from)) << "the forearm hides the band at " << p_world.transpose();
      const double inside_px = reach.wristInsidePx(reach.wristFor(p_world, *from));
      EXPECT_GE(inside_px + 20.0, best_inside_px) << p_world.transpose();
      if (facing_inside_px && from->dot(facing) < 1.0 - 1e-9) {
        ++turned;
        EXPECT_GT(inside_px, *facing_inside_px + 20.0)
            << "turned for less than 20 px at " << p_world.transpose();
      }
    }
  }
  EXPECT_GT(turned, 0) << "no point where turning was worth it: the test shows nothing";
  EXPECT_LT(none, 60);
}

TEST(TouchGuide, WithNoContactsItSaysTouchAnywhere) {
  sim::Scenario scenario = sim::readScenario(modelFile("scenarios/mug.yaml"));
  scenario.calibration.method = sim::Scenario::Calibration::Method::kPoses;  // quicker; no touch needed
  sim::SimulatedExploration exploration(scenario, Method::kBest, 1);
  TouchGuide guide(exploration.session().model(), reachOf(exploration));
  const TouchAdvice& advice = guide.update(exploration.session());
  EXPECT_EQ(advice.kind, TouchAdvice::Kind::kAnywhere);
  EXPECT_EQ(advice.text, "Touch the object anywhere");
  EXPECT_TRUE(advice.p_world.allFinite());
  EXPECT_EQ(advice.known_share, 0.0);
}

TEST(TouchGuide, ContactsInOnePlaceLeaveTheRestUnknownAndItSaysSo) {
  sim::SimulatedExploration exploration(sim::readScenario(modelFile("scenarios/mug.yaml")), Method::kBest, 1);
  // The first ring's first part only.
  while (exploration.session().contacts().size() < 60 && exploration.step()) {
  }
  ASSERT_GE(exploration.session().contacts().size(), 60u);
  TouchGuide guide(exploration.session().model(), reachOf(exploration));
  const TouchAdvice& advice = guide.update(exploration.session());
  EXPECT_TRUE(advice.patch_only);
  EXPECT_EQ(advice.kind, TouchAdvice::Kind::kHere);
  EXPECT_NE(advice.text.find("Known only near the touched patch"), std::string::npos) << advice.text;
  // What lies 3 cm beyond the patch is as unknown as before any touch.
  Vector3 centre = Vector3::Zero();
  for (const ContactPoint& contact : exploration.session().contacts())
    centre += contact.p_world / static_cast<double>(exploration.session().contacts().size());
  const double prior_sd = guide.surface().surface().options().prior_sd_m;
  double farthest = 0.0;
  for (const ContactPoint& contact : exploration.session().contacts())
    farthest = std::max(farthest, (contact.p_world - centre).norm());
  for (const Vector3& away :
       std::vector<Vector3>{Vector3::UnitX(), Vector3::UnitY(), -Vector3::UnitY(), Vector3::UnitZ()}) {
    const Vector3 p = centre + (farthest + 0.03) * away;
    EXPECT_GT(guide.surface().surface().predict(p).sd_m(), 0.9 * prior_sd) << p.transpose();
  }
  // And the marker is beside the patch, where its surface goes on.
  double nearest = 1e300;
  for (const ContactPoint& contact : exploration.session().contacts())
    nearest = std::min(nearest, (contact.p_world - advice.p_world).norm());
  EXPECT_LT(nearest, 0.03);
}

// The wrist for a touch, checked against the true cameras: in both images and not behind the
// forearm as either camera sees it.
bool bandSeenByTrueCameras(const sim::Scenario& scenario, const HandReach& reach, const TouchAdvice& advice) {
  const std::optional<Vector3> from = reach.approachFrom(advice.p_world, advice.normal_world);
  if (!from) return false;
  const Vector3 p_wrist = reach.wristFor(advice.p_world, *from);
  const vision::StereoRig rig = vision::makeParallelRig(scenario.baseline_m, scenario.focal_px);
  const Transform3 T_world_left = scenario.T_world_left();
  const Vector3 p_left = T_world_left.inverse() * p_wrist;
  const auto uv_left = rig.left.project(p_left), uv_right = rig.right.project(rig.T_right_left * p_left);
  if (!uv_left || !uv_right || !rig.left.contains(*uv_left) || !rig.right.contains(*uv_right)) return false;
  const Vector3 forearm = (p_wrist - advice.p_world).normalized();
  for (const Vector3& camera : std::vector<Vector3>{
           T_world_left.translation(), T_world_left * rig.T_right_left.inverse().translation()}) {
    if ((camera - p_wrist).normalized().dot(forearm) > std::cos(degToRad(reach.forearm_hides_deg)))
      return false;
  }
  return true;
}

TEST(TouchGuide, GuidedNeverAsksForAPointOutsideTheHandsReach) {
  const sim::Scenario scenario = guided("mug");
  sim::SimulatedExploration exploration(scenario, Method::kBest, 1);
  // Each guided stroke runs on while what lies beside it is unknown: a few asks take a while.
  while (exploration.adviceGiven().size() < 4 && exploration.step()) {
  }
  const std::vector<TouchAdvice>& advice = exploration.adviceGiven();
  ASSERT_GE(advice.size(), 4u) << "a guided session asks again and again";
  const HandReach reach = reachOf(exploration);
  int asked = 0;
  for (const TouchAdvice& a : advice) {
    if (a.kind != TouchAdvice::Kind::kHere) continue;
    ++asked;
    EXPECT_GE(a.p_world.z(), reach.table_clearance_m) << "under the table's clearance";
    EXPECT_GE(a.normal_world.z(), reach.lowest_normal_z) << "a surface facing down";
    EXPECT_TRUE(bandSeenByTrueCameras(scenario, reach, a)) << a.p_world.transpose();
    EXPECT_TRUE(std::isfinite(a.sd_m) && a.sd_m > 0.0);
  }
  EXPECT_GE(asked, 3);
  // A guided session's strokes are more than the sweep's first.
  EXPECT_GE(exploration.session().counters().touches, 3);
}

TEST(SurfaceProgress, TheTouchedSurfaceComesCloserToTheTruthTouchByTouch) {
  sim::SimulatedExploration exploration(sim::readScenario(modelFile("scenarios/mug.yaml")), Method::kBest, 1);
  while (exploration.elapsed_s() < 30.0 && exploration.step()) {
  }
  const ExplorationSession& session = exploration.session();
  // Every contact belongs to a touch, in order per finger.
  std::array<long long, hand::kFingerCount> last{};
  for (const ContactPoint& contact : session.contacts()) {
    ASSERT_GE(contact.touch, 1);
    ASSERT_LE(contact.touch, session.counters().touches);
    EXPECT_GE(contact.touch, last[static_cast<int>(contact.finger)]);
    last[static_cast<int>(contact.finger)] = contact.touch;
  }
  const SurfaceProgress progress = surfaceProgress(session, exploration.truth()->surface);
  ASSERT_GE(progress.steps.size(), 3u);
  EXPECT_EQ(progress.touches, session.counters().touches);
  EXPECT_LT(progress.steps.back().chamfer_m, 0.5 * progress.steps.front().chamfer_m);
  EXPECT_GT(progress.steps.back().f_score_5mm, progress.steps.front().f_score_5mm);
  // The counts are the first steps past their thresholds.
  for (const SurfaceProgress::Step& step : progress.steps) {
    if (step.chamfer_m <= 0.005) {
      ASSERT_TRUE(progress.touches_to_chamfer_5mm);
      EXPECT_LE(*progress.touches_to_chamfer_5mm, step.touch);
    } else if (progress.touches_to_chamfer_5mm) {
      EXPECT_GT(step.touch, 0);
    }
  }
  if (progress.touches_to_chamfer_5mm) {
    const auto first = std::find_if(progress.steps.begin(), progress.steps.end(),
                                    [](const SurfaceProgress::Step& s) { return s.chamfer_m <= 0.005; });
    ASSERT_NE(first, progress.steps.end());
    EXPECT_EQ(first->touch, *progress.touches_to_chamfer_5mm);
  }
  ASSERT_TRUE(progress.chamfer_m);
  EXPECT_EQ(*progress.chamfer_m, progress.steps.back().chamfer_m);
}

}  // namespace
}  // namespace hx::explore
