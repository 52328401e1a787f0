// SPDX-License-Identifier: MIT
#include "calibration/touch_calibration.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/units.h"
#include "glove/glove_profile.h"
#include "glove/simulated_glove.h"
#include "hand/human_hand.h"
#include "hand/kinematics.h"
#include "hand/person.h"
#include "sim/pose_hold.h"
#include "support/touch_world.h"

namespace hx::calibration {
namespace {

using hand::Finger;
using testing::TouchWorld;

const std::vector<Finger> kFiveFingers(hand::kAllFingers.begin(), hand::kAllFingers.end());

TouchCalibrationOptions noiseless() {
  TouchCalibrationOptions options;
  options.touch_sd_mm = 0.01;  // the touches are exact: the priors must not pull
  options.folds = 0;
  return options;
}

TEST(TouchCalibration, RecoversAKnownPersonFromNoiselessTouches) {
  TouchWorld world(3);
  const glove::GloveCalibration start = world.perturbedStart(5);
  const std::vector<Touch> touches = world.touches(150, kFiveFingers);
  const HandCalibration result =
      calibrateByTouch(world.model(), start, hand::defaultT_band_wrist(), touches, noiseless());

  const Transform3 T_band_wrist_true = world.person().T_band_wrist(0.0);
  EXPECT_GT(mToMm((hand::defaultT_band_wrist().translation() - T_band_wrist_true.translation()).norm()), 3.0);
  EXPECT_LT(mToMm((result.T_band_wrist.translation() - T_band_wrist_true.translation()).norm()), 0.5);
  EXPECT_LT(radToDeg(rotationDistance(result.T_band_wrist, T_band_wrist_true)), 0.5);
  // Every bone of every finger, joint to joint, from the wrist out: offsets with no joint
  // between them (the palm's) only show as their sum.
  const hand::HandModel estimated = result.scaledModel(world.model());
  const hand::JointVector flat = hand::JointVector::Zero(world.model().dof());
  const std::vector<Transform3> T_wrist_true = hand::forwardKinematics(world.person().hand(), flat);
  const std::vector<Transform3> T_wrist_estimated = hand::forwardKinematics(estimated, flat);
  int bones = 0;
  for (hand::Finger finger : hand::kAllFingers) {
    int end = world.model().fingertipFrame(finger);
    for (int f = world.model().frames()[end].parent; f >= 0; f = world.model().frames()[f].parent) {
      if (world.model().frames()[f].joint < 0 && f != 0) continue;
      const Vector3 bone_true = T_wrist_true[end].translation() - T_wrist_true[f].translation();
      const Vector3 bone_estimated =
          T_wrist_estimated[end].translation() - T_wrist_estimated[f].translation();
      if (bone_true.norm() > 1e-6) {
        EXPECT_LT((bone_estimated - bone_true).norm() / bone_true.norm(), 0.01)
            << world.model().frames()[f].name << " to " << world.model().frames()[end].name;
        ++bones;
      }
      end = f;
    }
  }
  EXPECT_EQ(bones, 22);  // four a finger, five where the palm cups (ring, little), four the thumb
  EXPECT_LT(result.residual_mm, 0.05);
  EXPECT_GT(result.residual_before_mm, 5.0);
  EXPECT_TRUE(result.unobserved.empty()) << result.unobserved.front();
}

TEST(TouchCalibration, FollowsABandThatCreepsUnderTheTouchesToWhereItSatAtTheLast) {
  // 150 touches half a second apart: the band creeps 3.7 mm over them.
  TouchWorld world(3, 0.0, 3.0, 0.5);
  const glove::GloveCalibration start = world.perturbedStart(5);
  const std::vector<Touch> touches = world.touches(150, kFiveFingers);
  const double end_s = touches.back().samples.back().time.seconds();
  const Transform3 T_band_wrist_first = world.person().T_band_wrist(0.0);
  const Transform3 T_band_wrist_last = world.person().T_band_wrist(end_s);
  const Vector3 creep_true_mm_per_min = (T_band_wrist_last.translation() - T_band_wrist_first.translation()) *
                                        (60.0 / kMetresPerMillimetre / end_s);

  TouchCalibrationOptions creeping = noiseless();
  creeping.band_slip_mm_per_min = 3.0;
  const HandCalibration followed =
      calibrateByTouch(world.model(), start, hand::defaultT_band_wrist(), touches, creeping);
  EXPECT_LT(mToMm((followed.T_band_wrist.translation() - T_band_wrist_last.translation()).norm()), 0.5);
  EXPECT_LT(radToDeg(rotationDistance(followed.T_band_wrist, T_band_wrist_last)), 0.5);
  EXPECT_LT((followed.band_creep_mm_per_min - creep_true_mm_per_min).norm(), 0.2)
      << followed.band_creep_mm_per_min.transpose() << " against " << creep_true_mm_per_min.transpose();
  EXPECT_LT(followed.residual_mm, 0.05);
  EXPECT_EQ(followed.band_slip_mm_per_min, 3.0) << "a session on it keeps the creep it was solved with";

  // A band assumed to hold still lands between where it sat, and fits the touches worse.
  TouchCalibrationOptions still = noiseless();
  still.band_slip_mm_per_min = 0.0;
  const HandCalibration held =
      calibrateByTouch(world.model(), start, hand::defaultT_band_wrist(), touches, still);
  EXPECT_EQ(held.band_creep_mm_per_min, Vector3::Zero());
  EXPECT_EQ(held.band_slip_mm_per_min, 0.0);
  EXPECT_GT(mToMm((held.T_band_wrist.translation() - T_band_wrist_last.translation()).norm()), 1.0);
  EXPECT_GT(held.residual_mm, 10.0 * followed.residual_mm);

  // A contact long before the last touch (a session closed by touches after it) has the band
  // where it crept from, as sure as the creep is: its covariance grows with the time between,
  // and at the last touch it is the contact's own. A band held still has no creep to carry.
  const Touch& touch = touches.front();
  const auto covariance = [&](const HandCalibration& calibration, double before_s) {
    return fingertipCovariance(calibration, calibration.scaledModel(world.model()), touch.finger,
                               touch.samples.front(), before_s);
  };
  EXPECT_EQ(covariance(followed, 0.0), fingertipCovariance(followed, followed.scaledModel(world.model()),
                                                           touch.finger, touch.samples.front()));
  EXPECT_GT(covariance(followed, 120.0).trace(), covariance(followed, 0.0).trace());
  EXPECT_GT(covariance(followed, 240.0).trace(), covariance(followed, 120.0).trace());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix3>(covariance(followed, 240.0)).eigenvalues().minCoeff(),
            0.0);
  EXPECT_EQ(covariance(held, 120.0), covariance(held, 0.0));
}

TEST(TouchCalibration, RecoversTheGloveItWasNotGiven) {
  TouchWorld world(4);
  const glove::GloveCalibration start = world.perturbedStart(6);
  const HandCalibration result = calibrateByTouch(world.model(), start, hand::defaultT_band_wrist(),
                                                  world.touches(150, kFiveFingers), noiseless());
  // On poses it has not seen, the joint angles are the true ones again.
  double before = 0.0, after = 0.0;
  int count = 0;
  for (int i = 0; i < 50; ++i) {
    const hand::JointVector theta = world.pose();
    const Eigen::VectorXd raw = world.glove().read(theta);
    const hand::JointVector from_start = start.jointAngles(raw), from_touches = result.glove.jointAngles(raw);
    for (int j = 0; j < theta.size(); ++j) {
      if (world.start().profile().jointSources()[j].kind != glove::JointSource::Kind::kSensor) continue;
      before += std::pow(from_start[j] - theta[j], 2);
      after += std::pow(from_touches[j] - theta[j], 2);
      ++count;
    }
  }
  EXPECT_GT(radToDeg(std::sqrt(before / count)), 2.0);
  EXPECT_LT(radToDeg(std::sqrt(after / count)), 0.5);
}

TEST(TouchCalibration, TouchesWithOneFingerDoNotClaimToCalibrateTheOthers) {
  TouchWorld world(5);
  const HandCalibration result = calibrateByTouch(world.model(), world.start(), hand::defaultT_band_wrist(),
                                                  world.touches(30, {Finger::kIndex}), noiseless());
  ASSERT_EQ(result.calibrated_fingers, std::vector<Finger>{Finger::kIndex});
  // The other fingers' own bones are the model's still, and the note says so.
  for (hand::Finger finger : {Finger::kThumb, Finger::kMiddle, Finger::kRing, Finger::kLittle}) {
    const int tip = world.model().fingertipFrame(finger);
    EXPECT_EQ(result.bone_scales[tip], 1.0) << hand::fingerName(finger);
    const std::string who =
        std::string("the ") + hand::fingerName(finger) + (finger == Finger::kThumb ? "" : " finger");
    bool named = false;
    for (const std::string& note : result.unobserved)
      named = named || note.find(who + " was not touched") == 0;
    EXPECT_TRUE(named) << hand::fingerName(finger);
  }
  for (const Uncertainty& u : result.uncertainties)
    EXPECT_EQ(u.parameter.find("ring"), std::string::npos) << u.parameter;
}

TEST(TouchCalibration, MoreTouchesNeverMakeTheHeldOutResidualWorse) {
  TouchWorld world(6, 4.0);
  // Real touches: each lands within a couple of millimetres of its dot.
  std::vector<Touch> all = world.touches(60, kFiveFingers);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> aim(0.0, mmToM(1.0));
  for (Touch& touch : all) touch.target.p_world += Vector3(aim(rng), aim(rng), aim(rng));
  double previous = std::numeric_limits<double>::infinity();
  for (int count : {20, 40, 60}) {
    const std::vector<Touch> some(all.begin(), all.begin() + count);
    const HandCalibration result =
        calibrateByTouch(world.model(), world.start(), hand::defaultT_band_wrist(), some);
    EXPECT_LE(result.heldout_residual_mm, previous * 1.05) << count << " touches";
    EXPECT_LT(result.heldout_residual_mm, result.residual_before_mm) << count << " touches";
    previous = result.heldout_residual_mm;
  }
}

TEST(TouchCalibration, ReportsUncertaintiesThatShrinkWithTouches) {
  TouchWorld world(7, 4.0);
  const std::vector<Touch> all = world.touches(60, kFiveFingers);
  const auto bandSd = [&](int count) {
    const HandCalibration result = calibrateByTouch(world.model(), world.start(), hand::defaultT_band_wrist(),
                                                    std::vector<Touch>(all.begin(), all.begin() + count));
    EXPECT_FALSE(result.uncertainties.empty());
    return result.uncertainties.front().sd;  // band x, mm
  };
  EXPECT_LT(bandSd(60), bandSd(15));
}

// The parameters' covariance is computed in an order of our own, not by where the parameter
// blocks happen to lie in memory: two calibrations from the same touches, their blocks
// elsewhere on the heap, agree to the last digit (a guided session's choices hang on it). It is
// symmetric and positive semi-definite, and the sd it reports are its diagonal.
TEST(TouchCalibration, ItsParameterCovarianceIsTheSameOnEveryRun) {
  TouchWorld world(7, 4.0);
  const std::vector<Touch> touches = world.touches(30, kFiveFingers);
  const auto calibrate = [&] {
    return calibrateByTouch(world.model(), world.start(), hand::defaultT_band_wrist(), touches);
  };
  const HandCalibration first = calibrate();
  const std::vector<std::vector<double>> elsewhere(97, std::vector<double>(53, 1.0));
  const HandCalibration second = calibrate();
  const Eigen::MatrixXd& covariance = first.parameter_covariance.matrix;
  ASSERT_GT(covariance.rows(), 6);
  ASSERT_EQ(covariance.rows(), second.parameter_covariance.matrix.rows());
  EXPECT_EQ((covariance - second.parameter_covariance.matrix).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LE((covariance - covariance.transpose()).cwiseAbs().maxCoeff(),
            1e-12 * covariance.cwiseAbs().maxCoeff());
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(covariance).eigenvalues();
  EXPECT_GE(eigenvalues.minCoeff(), -1e-12 * eigenvalues.maxCoeff());
  ASSERT_EQ(first.uncertainties.front().parameter, "band x");
  EXPECT_NEAR(first.uncertainties.front().sd, mToMm(std::sqrt(covariance(3, 3))), 1e-12);
}

TEST(TouchCalibration, RefusesTouchesItCannotUse) {
  TouchWorld world(8);
  const auto refused = [&](const std::vector<Touch>& touches, const std::string& expected) {
    try {
      calibrateByTouch(world.model(), world.start(), hand::defaultT_band_wrist(), touches);
      ADD_FAILURE() << "accepted; expected " << expected;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused(world.touches(3, kFiveFingers), "at least 6 touches");
  std::vector<Touch> no_contact = world.touches(10, kFiveFingers);
  no_contact[6].samples.clear();
  refused(no_contact, "touch 7 (dot 1, index) has no contact");
  std::vector<Touch> nan = world.touches(10, kFiveFingers);
  nan[2].samples[0].raw.setConstant(std::nan(""));
  refused(nan, "touch 3");
  std::vector<Touch> wrong_size = world.touches(10, kFiveFingers);
  wrong_size[1].samples[0].raw.resize(4);
  refused(wrong_size, "expected 23 sensor values");
  // One finger held in one pose, the wrist turned: nothing but that fingertip is observed.
  std::vector<Touch> one_pose = world.touches(10, {Finger::kIndex});
  for (Touch& touch : one_pose) touch.samples[0].raw = one_pose[0].samples[0].raw;
  refused(one_pose, "a degenerate set of touches");
  // Touches that contradict each other, by less than a gross outlier: every other one 10 mm
  // higher (the band moved back and forth).
  std::vector<Touch> moved = world.touches(40, kFiveFingers);
  for (std::size_t i = 0; i < moved.size(); i += 2) moved[i].target.p_world.z() += 0.010;
  refused(moved, "the calibration is refused: its held-out residual is");
  // Too many far off to outvote: 3 of 40 (more than 5 %), each 50 mm from where it was meant.
  std::vector<Touch> far = world.touches(40, kFiveFingers);
  for (std::size_t i : {4u, 17u, 30u}) far[i].target.p_world.x() += 0.05;
  refused(far,
          "the calibration is refused: 3 of 40 touches land more than 15.0 mm from their targets "
          "(dot 1, little; dot 1, middle; dot 1, thumb)");
}

TEST(TouchCalibration, LeavesOutATouchFarFromItsTargetAndNamesIt) {
  TouchWorld world(3);
  const glove::GloveCalibration start = world.perturbedStart(5);
  std::vector<Touch> touches = world.touches(150, kFiveFingers);
  // The operator touched another dot, 60 mm away, with the thumb.
  touches[40].target.p_world += Vector3(0.06, 0.0, 0.0);
  touches[40].target.dot = 7;
  TouchCalibrationOptions options = noiseless();
  options.folds = 5;
  const HandCalibration result =
      calibrateByTouch(world.model(), start, hand::defaultT_band_wrist(), touches, options);

  ASSERT_EQ(result.leftOut(), std::vector<std::string>{"dot 7, thumb"});
  EXPECT_TRUE(result.residuals[40].left_out);
  EXPECT_NEAR(result.residuals[40].after_mm, 60.0, 1.0);
  EXPECT_TRUE(std::isnan(result.residuals[40].heldout_mm));
  // The rest calibrate as if it had not been made; the RMS is over them.
  const Transform3 T_band_wrist_true = world.person().T_band_wrist(0.0);
  EXPECT_LT(mToMm((result.T_band_wrist.translation() - T_band_wrist_true.translation()).norm()), 0.5);
  EXPECT_LT(radToDeg(rotationDistance(result.T_band_wrist, T_band_wrist_true)), 0.5);
  EXPECT_LT(result.residual_mm, 0.05);
  EXPECT_LT(result.heldout_residual_mm, 0.5);
  EXPECT_NE(describeCalibration(result).find("left out, far from its target: dot 7, thumb (6"),
            std::string::npos)
      << describeCalibration(result);
}

}  // namespace
}  // namespace hx::calibration
