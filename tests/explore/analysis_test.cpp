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

/// Points along the edges a person traces on a 150 x 50 x 120 mm box: its top rim and its four
/// vertical edges (or, `without_far_rim`, the rim's side away from the operator left out, as a
/// band lost behind the box leaves it), turned by `yaw` about `centre`, each moved by a
/// Gaussian error of `sd_m` per axis.
std::vector<Vector3> boxEdgePoints(double yaw, const Vector3& centre, double sd_m,
                                   bool without_far_rim = false) {
  const Matrix3 R = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> error(0.0, sd_m);
  std::vector<Vector3> points;
  const double x = 0.075, y = 0.025, z = 0.12;
  for (int i = 0; i <= 100; ++i) {
    const double s = i / 100.0;
    for (const Vector3& p :
         {Vector3(-x + 2 * x * s, -y, z), Vector3(-x + 2 * x * s, y, z), Vector3(-x, -y + 2 * y * s, z),
          Vector3(x, -y + 2 * y * s, z), Vector3(x, y, z * s), Vector3(-x, -y, z * s), Vector3(x, -y, z * s),
          Vector3(-x, y, z * s)}) {
      if (without_far_rim && p.y() == y && p.z() == z) continue;
      points.push_back(centre + R * p + Vector3(error(rng), error(rng), error(rng)));
    }
  }
  return points;
}

TEST(BoxFit, RecoversTheEdgesOfAnUprightBoxFromPointsOnItsEdges) {
  const Vector3 centre(0.02, -0.01, 0.0);
  const BoxFit box = fitUprightBox(boxEdgePoints(0.3, centre, 0.0));
  ASSERT_TRUE(box.valid);
  EXPECT_NEAR(box.edges_m.x(), 0.150, 1e-4);
  EXPECT_NEAR(box.edges_m.y(), 0.050, 1e-4);
  EXPECT_NEAR(box.edges_m.z(), 0.120, 1e-9);
  EXPECT_NEAR(std::remainder(box.yaw_rad - 0.3, 3.14159265358979), 0.0, 5e-4);
  EXPECT_LT((box.centre - centre).norm(), 1e-4);
}

// Contacts scatter by millimetres and a few stray by centimetres: the box is where its faces'
// points are, not where the farthest of them lie (the rectangle around them is 2 cm wider).
TEST(BoxFit, FacesSitAtTheirPointsNotAtTheOutermostOnes) {
  const Vector3 centre(-0.01, 0.03, 0.0);
  for (bool without_far_rim : {false, true}) {
    std::vector<Vector3> points = boxEdgePoints(-0.4, centre, 0.002, without_far_rim);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> stray(-0.02, 0.02);
    for (std::size_t i = 0; i < points.size(); i += 97)
      points[i] += Vector3(stray(rng), stray(rng), stray(rng));
    const BoxFit box = fitUprightBox(points);
    ASSERT_TRUE(box.valid);
    EXPECT_NEAR(box.edges_m.x(), 0.150, 0.001) << without_far_rim;
    EXPECT_NEAR(box.edges_m.y(), 0.050, 0.001) << without_far_rim;
    EXPECT_NEAR(box.edges_m.z(), 0.120, 0.001) << without_far_rim;
    EXPECT_NEAR(std::remainder(box.yaw_rad + 0.4, 3.14159265358979), 0.0, 0.01) << without_far_rim;
    EXPECT_LT((box.centre - centre).norm(), 0.001) << without_far_rim;
  }
}

// Points that are not on a box's faces draw its faces into their middle: a ball's box is the
// one around it (less the outermost 2 % of its points each way), not a sliver.
TEST(BoxFit, ACloudThatIsNoBoxGetsTheBoxAroundIt) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> direction(0.0, 1.0);
  std::vector<Vector3> points;
  for (int i = 0; i < 3000; ++i) {
    const Vector3 d = Vector3(direction(rng), direction(rng), direction(rng)).normalized();
    points.push_back(Vector3(0.01, 0.0, 0.04) + 0.04 * d);
  }
  const BoxFit box = fitUprightBox(points);
  ASSERT_TRUE(box.valid);
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(box.edges_m[axis], 0.08, 0.006) << axis;
}

}  // namespace
}  // namespace hx::explore
