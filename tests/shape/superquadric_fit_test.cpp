// SPDX-License-Identifier: MIT
#include "shape/superquadric_fit.h"

#include <gtest/gtest.h>

#include <random>

#include "support/superquadric_clouds.h"

namespace hx::shape {
namespace {

Superquadric shapeOf(const Vector3& size, double e1, double e2,
                     const Transform3& pose = Transform3::Identity()) {
  Superquadric sq;
  sq.size_m = size;
  sq.epsilon = Eigen::Vector2d(e1, e2);
  sq.T_cloud_sq = pose;
  return sq;
}

std::string errorOf(const std::vector<Vector3>& points) {
  try {
    fitSuperquadric(points);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SuperquadricFit, ASampledSuperquadricRefitsToItself) {
  Transform3 pose = Transform3::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Vector3(0.3, -0.1, 0.2);
  // An ellipsoid, a cylinder, a rounded box and a pinched one: semi-axes in metres.
  for (const Superquadric& truth :
       {shapeOf({0.04, 0.03, 0.06}, 1.0, 1.0, pose), shapeOf({0.03, 0.03, 0.08}, 0.1, 1.0, pose),
        shapeOf({0.05, 0.02, 0.03}, 0.3, 0.3, pose), shapeOf({0.04, 0.05, 0.03}, 1.6, 0.5, pose)}) {
    const SuperquadricFit fit = fitSuperquadric(testing::surfacePoints(truth, 500, 5));
    EXPECT_LT(testing::surfaceChamfer(fit.shape, truth), 0.01 * truth.size_m.maxCoeff())
        << "truth " << truth.size_m.transpose() << " e " << truth.epsilon.transpose() << "; fit "
        << fit.shape.size_m.transpose() << " e " << fit.shape.epsilon.transpose();
    EXPECT_LT(fit.sigma_m, 0.01 * truth.size_m.maxCoeff());
  }
}

TEST(SuperquadricFit, MovingTurningAndScalingTheCloudMovesTurnsAndScalesTheFit) {
  std::mt19937_64 random(11);
  const testing::SampledCloud cloud =
      testing::stressCloud(testing::randomSuperquadric(random), 400, 0.8, 0.05, 0.1, 3);
  const SuperquadricFit in_metres = fitSuperquadric(cloud.points);
  // The same cloud in millimetres, turned, and 1e5 mm from the origin.
  Transform3 T_far_near = Transform3::Identity();
  T_far_near.linear() = Eigen::AngleAxisd(2.0, Vector3(-1, 0.5, 2).normalized()).toRotationMatrix();
  T_far_near.translation() = Vector3(1e5, -1e5, 1e5);
  std::vector<Vector3> far;
  for (const Vector3& p : cloud.points) far.push_back(T_far_near * (1000.0 * p));
  const SuperquadricFit in_millimetres = fitSuperquadric(far);
  const auto moved = [&](Superquadric sq) {
    sq.size_m *= 1000.0;
    sq.T_cloud_sq.translation() *= 1000.0;
    sq.T_cloud_sq = T_far_near * sq.T_cloud_sq;
    return sq;
  };
  // The same surface: every point of the cloud is as far from it, in millimetres.
  const Superquadric expected = moved(in_metres.shape);
  for (const Vector3& p : cloud.points) {
    ASSERT_NEAR(radialDistance(in_millimetres.shape, T_far_near * (1000.0 * p)),
                1000.0 * radialDistance(in_metres.shape, p), 1e-6 * expected.size_m.maxCoeff());
  }
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    EXPECT_NEAR(in_millimetres.inlier_probability[i], in_metres.inlier_probability[i], 1e-3);
  }
}

TEST(SuperquadricFit, OutliersAreFlaggedAndTheSurfaceKept) {
  const Superquadric truth = shapeOf({0.05, 0.03, 0.04}, 0.5, 0.8);
  const testing::SampledCloud cloud = testing::stressCloud(truth, 600, 1.0, 0.02, 0.3, 9);
  const SuperquadricFit fit = fitSuperquadric(cloud.points);
  int outliers = 0, flagged = 0, inliers = 0, kept = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    // An "outlier" that fell on the surface is no outlier to anyone: judge the far ones.
    if (cloud.outlier[i] && std::abs(radialDistance(truth, cloud.points[i])) > 0.005) {
      ++outliers;
      flagged += fit.inlier_probability[i] < 0.5;
    } else if (!cloud.outlier[i]) {
      ++inliers;
      kept += fit.inlier_probability[i] > 0.5;
    }
  }
  EXPECT_GT(flagged, 0.9 * outliers);
  EXPECT_GT(kept, 0.95 * inliers);
  EXPECT_LT(testing::surfaceChamfer(fit.shape, truth), 0.02 * truth.size_m.maxCoeff());
}

TEST(SuperquadricFit, ExponentsAndSizesStayInTheirBounds) {
  // A sharp cube (its exponents' truth is 0) and a star of e = 2.5: the fit stops at the
  // bounds, and is as close to the truth as the family's nearest member (the cube of e = 0.1,
  // the octahedron of e = 2) or closer.
  for (const auto& [e, nearest] : {std::pair{0.02, kMinEpsilon}, std::pair{2.5, kMaxEpsilon}}) {
    const Superquadric truth = shapeOf({0.04, 0.04, 0.04}, e, e);
    const SuperquadricFit fit = fitSuperquadric(testing::surfacePoints(truth, 600, 2));
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(fit.shape.epsilon[i], kMinEpsilon);
      EXPECT_LE(fit.shape.epsilon[i], kMaxEpsilon);
    }
    EXPECT_GT(fit.shape.size_m.minCoeff(), 0.0);
    EXPECT_LT(testing::surfaceChamfer(fit.shape, truth),
              testing::surfaceChamfer(shapeOf({0.04, 0.04, 0.04}, nearest, nearest), truth) + 0.0002)
        << "e = " << e << ": fit " << fit.shape.size_m.transpose() << " e " << fit.shape.epsilon.transpose();
  }
}

TEST(SuperquadricFit, BadCloudsAreRefusedSayingWhy) {
  const auto ball = testing::surfacePoints(shapeOf({0.05, 0.05, 0.05}, 1.0, 1.0), 50, 1);
  EXPECT_NE(errorOf({ball.begin(), ball.begin() + 10}).find("at least 11 points, the cloud has 10"),
            std::string::npos);
  auto with_nan = ball;
  with_nan[7].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf(with_nan).find("point 8 of 50 has a coordinate that is not a finite number"),
            std::string::npos);
  auto flat = ball;
  for (Vector3& p : flat) p.z() = 0.0;
  EXPECT_NE(errorOf(flat).find("lie in a plane"), std::string::npos);
  auto straight = ball;
  for (Vector3& p : straight) p = Vector3(p.x(), 2.0 * p.x(), -p.x());
  EXPECT_NE(errorOf(straight).find("lie on a line"), std::string::npos);
}

// Touches from above and around leave an object's bottom unseen; the table it stands on says
// where it ends. With it the fit rests on the table and comes closer to the truth.
TEST(SuperquadricFit, AShapeSeenFromAboveRestsOnItsTable) {
  Superquadric truth = shapeOf({0.04, 0.035, 0.05}, 0.3, 1.0);  // a can
  truth.T_cloud_sq.translation() = Vector3(0.01, -0.02, 0.05);  // standing on z = 0
  std::vector<Vector3> seen;
  std::mt19937_64 random(6);
  std::uniform_real_distribution<double> noise(-0.0015, 0.0015);
  for (const Vector3& p : testing::surfacePoints(truth, 1500, 4)) {
    // The upper half, touched with 1.5 mm of scatter.
    if (p.z() > 0.05) seen.push_back(p + Vector3(noise(random), noise(random), noise(random)));
  }
  SuperquadricFitOptions on_table;
  on_table.support = HalfSpace{Vector3::UnitZ(), 0.0};
  const SuperquadricFit free = fitSuperquadric(seen);
  const SuperquadricFit held = fitSuperquadric(seen, on_table);
  double lowest = 1.0;
  for (const Vector3& v : surfaceMesh(held.shape, 48).vertices) lowest = std::min(lowest, v.z());
  EXPECT_NEAR(lowest, 0.0, 0.002);  // it rests on the table
  EXPECT_LT(testing::surfaceChamfer(held.shape, truth), 0.5 * testing::surfaceChamfer(free.shape, truth));
  EXPECT_LT(testing::surfaceChamfer(held.shape, truth), 0.05 * truth.size_m.maxCoeff());
  // The plane is the cloud's, in any unit: in millimetres it is the same fit.
  std::vector<Vector3> seen_mm;
  for (const Vector3& p : seen) seen_mm.push_back(1000.0 * p);
  const SuperquadricFit held_mm = fitSuperquadric(seen_mm, on_table);
  EXPECT_LT((held_mm.shape.size_m / 1000.0 - held.shape.size_m).norm(), 1e-4);
}

TEST(SuperquadricFit, AWarmStartStaysWhereTheFitWas) {
  const Superquadric truth = shapeOf({0.05, 0.03, 0.04}, 0.5, 0.8);
  auto points = testing::stressCloud(truth, 300, 0.7, 0.05, 0.1, 4).points;
  const SuperquadricFit first = fitSuperquadric(points);
  // Three more contacts: the refit from the last fit barely moves.
  for (const Vector3& p : testing::surfacePoints(truth, 3, 99)) points.push_back(p);
  SuperquadricFitOptions warm;
  warm.start = first.shape;
  const SuperquadricFit refit = fitSuperquadric(points, warm);
  EXPECT_LT(testing::surfaceChamfer(refit.shape, first.shape), 0.01 * truth.size_m.maxCoeff());
}

// EMS's stress case (a 60 % partial view, noise, 40 % outliers) on eight random shapes, the
// benchmark's trials 9 to 16, where the quick search gets three wrong: the thorough search,
// starting also from where a cap's centre may lie, gets nearly all of them.
TEST(SuperquadricFit, TheThoroughSearchFindsPartialViewsThatTheQuickOneMisses) {
  std::mt19937_64 random(1);
  int quick_right = 0, thorough_right = 0;
  constexpr int kFirst = 9, kTrials = 8;
  for (int trial = 0; trial < kFirst + kTrials; ++trial) {
    const Superquadric truth = testing::randomSuperquadric(random);  // every trial draws its own
    if (trial < kFirst) continue;
    const testing::SampledCloud cloud = testing::stressCloud(truth, 2000, 0.6, 0.1, 0.4, 1000 + trial);
    SuperquadricFitOptions options;
    options.outlier_ratio = 0.4;
    const auto right = [&](SuperquadricSearch search) {
      options.search = search;
      const SuperquadricFit fit = fitSuperquadric(cloud.points, options);
      return testing::surfaceChamfer(fit.shape, cloud.truth) <= 0.05 * cloud.truth.size_m.maxCoeff();
    };
    quick_right += right(SuperquadricSearch::kQuick);
    thorough_right += right(SuperquadricSearch::kThorough);
  }
  EXPECT_GE(thorough_right, quick_right + 2) << "quick " << quick_right << " of " << kTrials;
  EXPECT_GE(thorough_right, kTrials - 1);
}

}  // namespace
}  // namespace hx::shape
