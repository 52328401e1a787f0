// SPDX-License-Identifier: MIT
#include "explore/analysis.h"

#include <gtest/gtest.h>

#include <random>

namespace hx::explore {
namespace {

TEST(PlaneFit, RecoversAKnownPlaneAndTheSpreadOfThePointsAboutIt) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::uniform_real_distribution<double> across(-0.08, 0.08);
  const Vector3 normal = Vector3(0.1, -0.2, 1.0).normalized();
  const Vector3 origin(0.01, 0.02, 0.03);
  const Vector3 u = normal.unitOrthogonal(), v = normal.cross(u);
  std::vector<Vector3> points;
  for (int i = 0; i < 5000; ++i)
    points.push_back(origin + across(rng) * u + across(rng) * v + noise(rng) * normal);
  const PlaneFit fit = fitPlane(points);
  ASSERT_TRUE(fit.valid);
  EXPECT_GT(fit.normal.dot(normal), 0.9999) << fit.normal.transpose();
  EXPECT_NEAR(fit.sigma_m, 0.005, 0.0002);
  EXPECT_NEAR(normal.dot(fit.centroid - origin), 0.0, 0.0005);
  ASSERT_EQ(fit.signed_distances_m.size(), points.size());
  EXPECT_NEAR(fit.signed_distances_m[7], fit.normal.dot(points[7] - fit.centroid), 1e-12);
}

TEST(PlaneFit, NeedsThreePointsThatAreNotOnALine) {
  EXPECT_EQ(fitPlane({Vector3::Zero(), Vector3::UnitX()}).reason, "fewer than three points");
  const PlaneFit on_a_line = fitPlane({Vector3::Zero(), Vector3::UnitX(), 2 * Vector3::UnitX()});
  EXPECT_FALSE(on_a_line.valid);
  EXPECT_EQ(on_a_line.reason, "the points lie on a line");
  EXPECT_TRUE(fitPlane({Vector3::Zero(), Vector3::UnitX(), Vector3::UnitY()}).valid);
}

TEST(PlaneFit, NeverFitsAPointWithoutCoordinates) {
  const double nan = std::nan("");
  for (const Vector3& bad : {Vector3(nan, 0, 0), Vector3(0, 0, INFINITY)}) {
    const PlaneFit fit = fitPlane({Vector3::Zero(), Vector3::UnitX(), Vector3::UnitY(), bad});
    EXPECT_FALSE(fit.valid) << "a NaN passes every other test and gives a plane of NaN";
    EXPECT_EQ(fit.reason, "a point has no finite coordinates");
    EXPECT_TRUE(fit.signed_distances_m.empty());
  }
}

TEST(TruthError, MeasuresTheDistanceToTheNearestSegment) {
  const std::vector<Segment> square{{Vector3(0, 0, 0), Vector3(1, 0, 0)},
                                    {Vector3(1, 0, 0), Vector3(1, 1, 0)}};
  const TruthError error = truthError({Vector3(0.5, 0.1, 0), Vector3(1.2, 0.5, 0), Vector3(2, 0, 0)}, square);
  EXPECT_NEAR(error.distances_m[0], 0.1, 1e-12);
  EXPECT_NEAR(error.distances_m[1], 0.2, 1e-12);
  EXPECT_NEAR(error.distances_m[2], 1.0, 1e-12);
  EXPECT_NEAR(error.max_m, 1.0, 1e-12);
  EXPECT_NEAR(error.median_m, 0.2, 1e-12);
}

TEST(BoxFit, RecoversTheEdgesOfAnUprightBoxFromPointsOnItsEdges) {
  const Matrix3 R = Eigen::AngleAxisd(0.3, Vector3::UnitZ()).toRotationMatrix();
  const Vector3 centre(0.02, -0.01, 0.0);
  std::vector<Vector3> points;
  const double x = 0.075, y = 0.025, z = 0.12;
  for (int i = 0; i <= 100; ++i) {
    const double s = i / 100.0;
    for (const Vector3& p :
         {Vector3(-x + 2 * x * s, -y, z), Vector3(-x + 2 * x * s, y, z), Vector3(-x, -y + 2 * y * s, z),
          Vector3(x, -y + 2 * y * s, z), Vector3(x, y, z * s), Vector3(-x, -y, z * s)}) {
      points.push_back(centre + R * p);
    }
  }
  const BoxFit box = fitUprightBox(points);
  ASSERT_TRUE(box.valid);
  EXPECT_NEAR(box.edges_m.x(), 0.150, 1e-4);
  EXPECT_NEAR(box.edges_m.y(), 0.050, 1e-4);
  EXPECT_NEAR(box.edges_m.z(), 0.120, 1e-9);
  EXPECT_NEAR(std::remainder(box.yaw_rad - 0.3, 3.14159265358979), 0.0, 5e-4);
  EXPECT_LT((box.centre - centre).norm(), 1e-4);
}

}  // namespace
}  // namespace hx::explore
