// SPDX-License-Identifier: MIT
// The simulated person drawn from a spread: the ideal one is the model, a realistic one
// spreads as the spec says, the same seed gives the same person, and the band creeps at
// the spec's rate.
#include "hand/person.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "hand/human_hand.h"
#include "hand/kinematics.h"

namespace hx::hand {
namespace {

double sampleSd(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;  // about a known mean of 0
  return std::sqrt(sum / static_cast<double>(values.size()));
}

TEST(Person, TheIdealOneIsTheModelWithItsBandWhereTheModelAssumes) {
  const HumanHand model = makeHumanHand();
  const Transform3 T_band_wrist = defaultT_band_wrist();
  const Person person(PersonSpec::ideal(), model.model, T_band_wrist, 7);
  EXPECT_TRUE(PersonSpec::ideal().isIdeal());
  EXPECT_FALSE(PersonSpec{}.isIdeal());
  for (std::size_t i = 0; i < model.model.frames().size(); ++i)
    EXPECT_TRUE(person.hand().frames()[i].offset.isApprox(model.model.frames()[i].offset, 0.0)) << i;
  for (double t_s : {0.0, 60.0, 600.0}) EXPECT_TRUE(person.T_band_wrist(t_s).isApprox(T_band_wrist, 0.0));
  EXPECT_EQ(person.bandOffset_mm(), 0.0);
  EXPECT_EQ(person.boneScaleRms_pct(), 0.0);
}

TEST(Person, ARealisticOneSpreadsAsTheSpecSaysAndOnlyInItsBones) {
  const HumanHand model = makeHumanHand();
  const Transform3 T_band_wrist = defaultT_band_wrist();
  const PersonSpec spec;  // 6 %, 8 mm, 6 deg, 1 mm/min
  std::vector<double> scales_pct, offsets_mm, turns_deg;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Person person(spec, model.model, T_band_wrist, seed);
    for (std::size_t i = 0; i < person.boneScales().size(); ++i) {
      if (model.model.frames()[i].offset.translation().norm() == 0.0) continue;
      const double pct = 100.0 * (person.boneScales()[i] - 1.0);
      EXPECT_LE(std::abs(pct), 3.0 * spec.segment_sd_pct + 1e-9) << "held within three sd";
      scales_pct.push_back(pct);
    }
    // The band is moved in its own frame: T_assumed_band = T_band_wrist_model * T_band_wrist^-1.
    const Transform3 T_assumed_band = T_band_wrist * person.T_band_wrist(0.0).inverse();
    for (int k = 0; k < 3; ++k) offsets_mm.push_back(mToMm(T_assumed_band.translation()[k]));
    const Eigen::AngleAxisd turn(T_assumed_band.linear());
    for (int k = 0; k < 3; ++k) turns_deg.push_back(radToDeg(turn.angle() * turn.axis()[k]));
    EXPECT_NEAR(person.bandOffset_mm(), mToMm(T_assumed_band.translation().norm()), 1e-9);
    // Only the bones change: the joints, their axes and the configurations are the model's.
    ASSERT_EQ(person.hand().joints().size(), model.model.joints().size());
    for (std::size_t j = 0; j < model.model.joints().size(); ++j)
      EXPECT_EQ(person.hand().joints()[j].axis, model.model.joints()[j].axis);
    EXPECT_EQ(person.hand().configurations().size(), model.model.configurations().size());
  }
  EXPECT_NEAR(sampleSd(scales_pct), spec.segment_sd_pct, 0.05 * spec.segment_sd_pct);
  EXPECT_NEAR(sampleSd(offsets_mm), spec.band_offset_sd_mm, 0.1 * spec.band_offset_sd_mm);
  EXPECT_NEAR(sampleSd(turns_deg), spec.band_offset_sd_deg, 0.1 * spec.band_offset_sd_deg);
}

TEST(Person, TheSameSeedIsTheSamePersonAndEachBoneIsItsScaledLength) {
  const HumanHand model = makeHumanHand();
  const Person a({}, model.model, defaultT_band_wrist(), 3);
  const Person b({}, model.model, defaultT_band_wrist(), 3);
  const Person c({}, model.model, defaultT_band_wrist(), 4);
  EXPECT_EQ(a.boneScales(), b.boneScales());
  EXPECT_TRUE(a.T_band_wrist(10.0).isApprox(b.T_band_wrist(10.0), 0.0));
  EXPECT_NE(a.boneScales(), c.boneScales());
  // In any pose, each frame sits its bone's scaled length from its parent.
  const JointVector& fist = model.model.configuration("fist");
  const std::vector<Transform3> model_frames = forwardKinematics(model.model, fist);
  const std::vector<Transform3> person_frames = forwardKinematics(a.hand(), fist);
  for (std::size_t i = 0; i < model_frames.size(); ++i) {
    const int parent = model.model.frames()[i].parent;
    if (parent < 0) continue;
    const double model_bone = (model_frames[i].translation() - model_frames[parent].translation()).norm();
    const double person_bone = (person_frames[i].translation() - person_frames[parent].translation()).norm();
    EXPECT_NEAR(person_bone, a.boneScales()[i] * model_bone, 1e-12) << model.model.frames()[i].name;
  }
}

TEST(Person, TheBandCreepsAtTheSpecsRate) {
  const HumanHand model = makeHumanHand();
  PersonSpec spec;
  spec.band_slip_mm_per_min = 2.0;
  const Person person(spec, model.model, defaultT_band_wrist(), 5);
  // Where the band is against where it started, in the band's frame: 2 mm a minute, straight.
  const auto moved_mm = [&](double t_s) {
    const Transform3 T_start_now = person.T_band_wrist(0.0) * person.T_band_wrist(t_s).inverse();
    EXPECT_TRUE(T_start_now.linear().isApprox(Matrix3::Identity(), 1e-12));
    return mToMm(T_start_now.translation().norm());
  };
  EXPECT_NEAR(moved_mm(60.0), 2.0, 1e-9);
  EXPECT_NEAR(moved_mm(90.0), 3.0, 1e-9);
  EXPECT_NEAR(moved_mm(0.0), 0.0, 1e-12);
}

}  // namespace
}  // namespace hx::hand
