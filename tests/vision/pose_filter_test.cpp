// SPDX-License-Identifier: MIT
#include "vision/pose_filter.h"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/units.h"

namespace hx::vision {
namespace {

constexpr double kRotationSd = 0.02;      // rad per axis: about a noisy frame's
constexpr double kTranslationSd = 0.001;  // m per axis

Matrix6 measurementCovariance() {
  Vector6 variance;
  variance << Vector3::Constant(kRotationSd * kRotationSd),
      Vector3::Constant(kTranslationSd * kTranslationSd);
  return variance.asDiagonal();
}

// The true pose at t: turning steadily about a tilted axis and moving across.
Transform3 turning(double t) {
  return makeTransform(Quaternion(Eigen::AngleAxisd(0.4 * t, Vector3(0.2, 1.0, 0.1).normalized())),
                       Vector3(0.05 * t, -0.02 * t, 0.8));
}

struct FilterErrors {
  double measured_rad = 0.0, filtered_rad = 0.0;  // RMS after the first second
  double mahalanobis_sq = 0.0;                    // the filtered errors' mean, by the filtered covariance
};

// Measures `truth` at 30 Hz for 20 s with white noise of the measurement covariance.
template <typename Truth>
FilterErrors filterNoisyPoses(Truth truth) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> unit;
  PoseFilter filter;
  FilterErrors errors;
  int counted = 0;
  for (int i = 0; i < 600; ++i) {
    const double t = i / 30.0;
    const Transform3 T_true = truth(t);
    Vector6 noise;
    for (int k = 0; k < 6; ++k) noise[k] = unit(rng) * (k < 3 ? kRotationSd : kTranslationSd);
    const Transform3 T_measured = T_true * fromTwist(noise);
    const FilteredPose filtered =
        filter.update(Timestamp::fromSeconds(t), T_measured, measurementCovariance());
    if (i < 30) continue;
    errors.measured_rad += std::pow(rotationDistance(T_measured, T_true), 2);
    errors.filtered_rad += std::pow(rotationDistance(filtered.T_left_band, T_true), 2);
    const Vector6 error = twistOf(filtered.T_left_band.inverse() * T_true);
    errors.mahalanobis_sq += error.dot(filtered.covariance.ldlt().solve(error));
    ++counted;
  }
  errors.measured_rad = std::sqrt(errors.measured_rad / counted);
  errors.filtered_rad = std::sqrt(errors.filtered_rad / counted);
  errors.mahalanobis_sq /= counted;
  return errors;
}

TEST(PoseFilter, TakesWhiteNoiseOutOfABandHeldStill) {
  const FilterErrors errors = filterNoisyPoses([](double) { return turning(0.0); });
  std::printf("held still: %.3f deg measured, %.3f deg filtered, mean d^2 %.2f\n",
              radToDeg(errors.measured_rad), radToDeg(errors.filtered_rad), errors.mahalanobis_sq);
  // How much it takes out is set by the white acceleration it allows against the noise.
  EXPECT_LT(errors.filtered_rad, 0.85 * errors.measured_rad);
  // And its covariance says how far off it is: 6 on average over the six dimensions.
  EXPECT_NEAR(errors.mahalanobis_sq, 6.0, 1.0);
}

TEST(PoseFilter, FollowsASteadyTurnWithoutLaggingBehindIt) {
  // Constant velocity is what the filter's model predicts exactly: once it has the velocity it
  // smooths without falling behind.
  const FilterErrors errors = filterNoisyPoses(turning);
  std::printf("turning: %.3f deg measured, %.3f deg filtered, mean d^2 %.2f\n", radToDeg(errors.measured_rad),
              radToDeg(errors.filtered_rad), errors.mahalanobis_sq);
  EXPECT_LT(errors.filtered_rad, 0.85 * errors.measured_rad);
  EXPECT_NEAR(errors.mahalanobis_sq, 6.0, 1.0);
}

TEST(PoseFilter, StartsAfreshAfterAGapOrAJumpItsMotionCannotExplain) {
  PoseFilter filter;
  const Matrix6 covariance = measurementCovariance();
  for (int i = 0; i < 10; ++i) {
    const FilteredPose filtered = filter.update(Timestamp::fromSeconds(i / 30.0), turning(0.0), covariance);
    EXPECT_EQ(filtered.restarted, i == 0);
  }
  // The band was lost for half a second: the next pose is taken as measured.
  const Transform3 T_elsewhere = turning(2.0);
  FilteredPose filtered = filter.update(Timestamp::fromSeconds(0.8), T_elsewhere, covariance);
  EXPECT_TRUE(filtered.restarted);
  EXPECT_TRUE(filtered.T_left_band.isApprox(T_elsewhere));
  EXPECT_TRUE(filtered.covariance.isApprox(covariance));
  // Turned by 30 degrees from one frame to the next: not a motion, a different fit.
  filter.update(Timestamp::fromSeconds(0.8 + 1.0 / 30.0), T_elsewhere, covariance);
  const Transform3 T_turned =
      T_elsewhere * fromTwist((Vector6() << degToRad(30.0), 0, 0, 0, 0, 0).finished());
  filtered = filter.update(Timestamp::fromSeconds(0.8 + 2.0 / 30.0), T_turned, covariance);
  EXPECT_TRUE(filtered.restarted);
  EXPECT_TRUE(filtered.T_left_band.isApprox(T_turned));
  // A frame of the same time again says nothing of the motion either.
  filtered = filter.update(Timestamp::fromSeconds(0.8 + 2.0 / 30.0), T_turned, covariance);
  EXPECT_TRUE(filtered.restarted);
}

TEST(PoseFilter, ItsCovarianceShrinksAsPosesAgreeAndStaysSymmetric) {
  PoseFilter filter;
  const Matrix6 covariance = measurementCovariance();
  FilteredPose filtered;
  for (int i = 0; i < 30; ++i)
    filtered = filter.update(Timestamp::fromSeconds(i / 30.0), turning(0.0), covariance);
  std::printf("covariance's trace: %.3g measured, %.3g filtered\n", covariance.trace(),
              filtered.covariance.trace());
  EXPECT_LT(filtered.covariance.trace(), 0.8 * covariance.trace());
  EXPECT_LT((filtered.covariance - filtered.covariance.transpose()).norm(), 1e-15);
  EXPECT_GT(filtered.covariance.ldlt().vectorD().minCoeff(), 0.0);
}

}  // namespace
}  // namespace hx::vision
