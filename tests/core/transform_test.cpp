// SPDX-License-Identifier: MIT
#include "core/transform.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/units.h"

namespace hx {
namespace {

Transform3 randomTransform(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  const Quaternion q(normal(rng), normal(rng), normal(rng), normal(rng));
  return makeTransform(q.normalized(), Vector3(normal(rng), normal(rng), normal(rng)));
}

TEST(Transform, FramesChainWithNeighboursCancelling) {
  std::mt19937 rng(1);
  const Transform3 T_world_band = randomTransform(rng);
  const Transform3 T_band_wrist = randomTransform(rng);
  const Vector3 p_wrist(0.01, -0.02, 0.03);
  const Vector3 p_world = (T_world_band * T_band_wrist) * p_wrist;
  EXPECT_TRUE(p_world.isApprox(T_world_band * (T_band_wrist * p_wrist), 1e-12));
  EXPECT_TRUE((T_world_band.inverse() * p_world).isApprox(T_band_wrist * p_wrist, 1e-12));
}

TEST(Transform, MakeTransformRejectsAMatrixThatIsNotARotation) {
  Matrix3 reflection = Matrix3::Identity();
  reflection(2, 2) = -1.0;
  try {
    makeTransform(reflection, Vector3::Zero());
    FAIL() << "a reflection was accepted as a rotation";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hx::makeTransform(): expected a rotation matrix"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(isRotation(Matrix3::Constant(std::nan(""))));
  EXPECT_FALSE(isRotation(2.0 * Matrix3::Identity()));
  EXPECT_TRUE(isRotation(Eigen::AngleAxisd(0.3, Vector3::UnitY()).toRotationMatrix()));
}

TEST(Transform, InterpolationHitsBothEndsAndHalvesTheAngle) {
  std::mt19937 rng(2);
  for (int i = 0; i < 20; ++i) {
    const Transform3 T0 = randomTransform(rng);
    const Transform3 T1 = randomTransform(rng);
    EXPECT_TRUE(interpolate(T0, T1, 0.0).isApprox(T0, 1e-9));
    EXPECT_TRUE(interpolate(T0, T1, 1.0).isApprox(T1, 1e-9));
    const Transform3 half = interpolate(T0, T1, 0.5);
    EXPECT_NEAR(rotationDistance(T0, half), rotationDistance(half, T1), 1e-9);
    EXPECT_NEAR(2.0 * rotationDistance(T0, half), rotationDistance(T0, T1), 1e-9);
    EXPECT_TRUE(half.translation().isApprox(0.5 * (T0.translation() + T1.translation()), 1e-12));
  }
}

TEST(Transform, ExtrapolationContinuesAtTheSameRate) {
  const Transform3 T0 = makeTransform(Quaternion::Identity(), Vector3::Zero());
  const Transform3 T1 = makeTransform(Quaternion(Eigen::AngleAxisd(0.2, Vector3::UnitZ())), Vector3(1, 0, 0));
  const Transform3 T2 = interpolate(T0, T1, 2.0);
  EXPECT_NEAR(rotationDistance(T0, T2), 0.4, 1e-12);
  EXPECT_TRUE(T2.translation().isApprox(Vector3(2, 0, 0)));
}

TEST(AverageRotation, IsBlindToTheSignOfEachQuaternion) {
  const Quaternion a(Eigen::AngleAxisd(0.1, Vector3::UnitX()));
  const Quaternion b(Eigen::AngleAxisd(0.3, Vector3::UnitX()));
  Quaternion b_flipped = b;
  b_flipped.coeffs() = -b.coeffs();
  const std::vector<Quaternion> rotations{a, b_flipped};
  const std::vector<double> weights{1.0, 1.0};
  const Quaternion mean = averageRotation(rotations, weights);
  EXPECT_NEAR(mean.angularDistance(Quaternion(Eigen::AngleAxisd(0.2, Vector3::UnitX()))), 0.0, 1e-9);
}

TEST(AverageRotation, WeightsPullTowardsTheHeavierRotation) {
  const std::vector<Quaternion> rotations{Quaternion::Identity(),
                                          Quaternion(Eigen::AngleAxisd(degToRad(20.0), Vector3::UnitY()))};
  const std::vector<double> weights{1.0, 3.0};
  const Quaternion mean = averageRotation(rotations, weights);
  EXPECT_LT(mean.angularDistance(rotations[1]), mean.angularDistance(rotations[0]));
}

TEST(AverageRotation, RejectsBadWeightsWithAMessage) {
  const std::vector<Quaternion> rotations{Quaternion::Identity()};
  const std::vector<double> none{};
  const std::vector<double> negative{-1.0};
  const std::vector<double> zero{0.0};
  EXPECT_THROW(averageRotation(rotations, none), std::invalid_argument);
  EXPECT_THROW(averageRotation(rotations, negative), std::invalid_argument);
  try {
    averageRotation(rotations, zero);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "hx::averageRotation(): expected at least one positive weight, got none");
  }
}

TEST(Twist, IsTheRotationVectorThenTheTranslationAndUndoesItsInverse) {
  const Vector3 axis = Vector3(1.0, -2.0, 0.5).normalized(), p(0.01, -0.02, 0.3);
  const double angle = degToRad(7.0);
  const Transform3 T_A_B = makeTransform(Quaternion(Eigen::AngleAxisd(angle, axis)), p);
  const Vector6 twist = twistOf(T_A_B);
  EXPECT_LT((twist.head<3>() - angle * axis).norm(), 1e-12);
  EXPECT_LT((twist.tail<3>() - p).norm(), 1e-12);
  EXPECT_LT(twistOf(Transform3::Identity()).norm(), 1e-15);
  // The inverse turns back about the same axis.
  EXPECT_LT((twistOf(T_A_B.inverse()).head<3>() + angle * axis).norm(), 1e-12);
}

}  // namespace
}  // namespace hx
