// SPDX-License-Identifier: MIT
#include "shape/shape_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "shape/superquadric_fit.h"
#include "shape/surface_metrics.h"
#include "support/superquadric_clouds.h"

namespace hx::shape {
namespace {

TEST(ShapeFit, KindsHaveTheirFileNames) {
  for (ShapeKind kind :
       {ShapeKind::kPlane, ShapeKind::kBox, ShapeKind::kSuperquadric, ShapeKind::kSuperquadrics}) {
    EXPECT_EQ(parseShapeKind(shapeKindName(kind)), kind);
  }
  EXPECT_FALSE(parseShapeKind("cylinder"));
}

TEST(ShapeFit, APlaneIsAFlatPrimitiveWithTheNormalAsZ) {
  std::vector<Vector3> points;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 5; ++j) points.emplace_back(0.01 * i, 0.01 * j, 0.002 * (i % 2));
  }
  points.emplace_back(0.05, 0.02, 0.05);  // one far off
  const ShapeFit fit = fitShape(points, ShapeKind::kPlane);
  ASSERT_EQ(fit.primitives.size(), 1u);
  const Primitive& plane = fit.primitives[0];
  EXPECT_EQ(plane.kind, Primitive::Kind::kPlane);
  EXPECT_GT(plane.T_cloud_primitive.linear().col(2).z(), 0.99);
  EXPECT_NEAR(plane.size_m.x(), 0.045, 1e-3);
  EXPECT_FALSE(fit.inliers.back());
  EXPECT_EQ(fit.parts.back(), -1);
  EXPECT_EQ(fit.inlierCount(), points.size() - 1);
  EXPECT_NEAR(fit.quality, 50.0 / 51.0, 1e-12);
}

TEST(ShapeFit, ABoxHasHalfItsEdgesAsSizesAndStandsOnTheTable) {
  Superquadric truth;
  truth.size_m = Vector3(0.04, 0.025, 0.03);
  truth.epsilon = Eigen::Vector2d(0.1, 0.1);
  truth.T_cloud_sq.translation() = Vector3(0.1, 0.0, 0.03);
  std::vector<Vector3> points = testing::surfacePoints(truth, 400, 3);
  const ShapeFit fit = fitShape(points, ShapeKind::kBox);
  const Primitive& box = fit.primitives.at(0);
  EXPECT_EQ(box.kind, Primitive::Kind::kBox);
  EXPECT_NEAR(box.size_m.x(), 0.04, 1e-3);
  EXPECT_NEAR(box.size_m.y(), 0.025, 1e-3);
  EXPECT_NEAR(box.T_cloud_primitive.translation().z(), 0.03, 1e-3);
  EXPECT_LT(fit.rms_m, 1e-3);
  EXPECT_EQ(box.surface().triangles.size(), 12u);
}

TEST(ShapeFit, ASuperquadricFitReportsEveryPoint) {
  Superquadric truth;
  truth.size_m = Vector3(0.05, 0.03, 0.04);
  const auto cloud = testing::stressCloud(truth, 300, 1.0, 0.02, 0.2, 5);
  const ShapeFit fit = fitShape(cloud.points, ShapeKind::kSuperquadric);
  EXPECT_EQ(fit.residuals_m.size(), cloud.points.size());
  EXPECT_EQ(fit.inliers.size(), cloud.points.size());
  EXPECT_NEAR(fit.quality, 300.0 / 360.0, 0.05);
  EXPECT_LT(fit.rms_m, 0.002);
}

// A tall body and, beside it, a small flat block.
std::pair<Superquadric, Superquadric> bodyAndBlock() {
  Superquadric body, block;
  body.size_m = Vector3(0.03, 0.03, 0.05);
  body.epsilon = Eigen::Vector2d(0.3, 1.0);
  block.size_m = Vector3(0.02, 0.012, 0.008);
  block.epsilon = Eigen::Vector2d(0.3, 0.3);
  block.T_cloud_sq.translation() = Vector3(0.055, 0.0, 0.0);
  return {body, block};
}

TEST(ShapeFit, TwoSeparateShapesDecomposeIntoTwoParts) {
  // Every point goes to its own part.
  const auto [body, block] = bodyAndBlock();
  std::vector<Vector3> points = testing::surfacePoints(body, 500, 1);
  const std::size_t on_body = points.size();
  for (const Vector3& p : testing::surfacePoints(block, 150, 2)) points.push_back(p);
  const ShapeFit fit = fitShape(points, ShapeKind::kSuperquadrics);
  ASSERT_EQ(fit.primitives.size(), 2u);
  const int body_part = fit.parts.front();
  int wrong = 0;
  for (std::size_t i = 0; i < points.size(); ++i) wrong += (fit.parts[i] == body_part) != (i < on_body);
  EXPECT_LT(wrong, 10);
  EXPECT_LT(fit.rms_m, 0.002);
}

// A stroke of contacts off the object (a glitch, or a ring's first few centimetres) is
// explained by a sliver, a part as thin as the contacts' scatter, better than by anything
// solid. No part is thinner than what counts as explained (3 % of the cloud's RMS radius).
TEST(ShapeFit, NoPartIsASliverWithinTheContactsScatter) {
  const auto [body, block] = bodyAndBlock();
  std::vector<Vector3> points = testing::surfacePoints(body, 500, 1);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> scatter(0.0, 0.0002);
  for (int i = 0; i < 80; ++i) {
    points.push_back(Vector3(0.045 + 0.0004 * i, 0.0, 0.01) +
                     Vector3(scatter(rng), scatter(rng), scatter(rng)));
  }
  Vector3 centroid = Vector3::Zero();
  for (const Vector3& p : points) centroid += p / static_cast<double>(points.size());
  double sum_squares = 0.0;
  for (const Vector3& p : points) sum_squares += (p - centroid).squaredNorm();
  const double rms_radius = std::sqrt(sum_squares / static_cast<double>(points.size()));
  const ShapeFit fit = fitShape(points, ShapeKind::kSuperquadrics);
  for (const Primitive& part : fit.primitives)
    EXPECT_GE(part.size_m.minCoeff(), 0.03 * rms_radius) << part.size_m.transpose();
}

// A session's refit after a few more contacts starts from the fit before: its parts stay
// where they were, while a previous fit far from the points gives way to a fresh one.
TEST(ShapeFit, ARefitAfterAFewMorePointsDoesNotJump) {
  const auto [body, block] = bodyAndBlock();
  std::vector<Vector3> points = testing::surfacePoints(body, 400, 1);
  for (const Vector3& p : testing::surfacePoints(block, 120, 2)) points.push_back(p);
  ShapeFitOptions options;
  options.previous = fitShape(points, ShapeKind::kSuperquadrics);
  ASSERT_EQ(options.previous->primitives.size(), 2u);
  for (const Vector3& p : testing::surfacePoints(body, 20, 3)) points.push_back(p);
  const ShapeFit refit = fitShape(points, ShapeKind::kSuperquadrics, options);
  ASSERT_EQ(refit.primitives.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const Primitive &before = options.previous->primitives[k], &after = refit.primitives[k];
    EXPECT_LT((after.T_cloud_primitive.translation() - before.T_cloud_primitive.translation()).norm(), 0.001);
    EXPECT_LT((after.size_m - before.size_m).cwiseAbs().maxCoeff(), 0.001);
  }

  ShapeFit one_part = fitShape(points, ShapeKind::kSuperquadric);
  one_part.kind = ShapeKind::kSuperquadrics;
  options.previous = one_part;
  EXPECT_EQ(fitShape(points, ShapeKind::kSuperquadrics, options).primitives.size(), 2u);
}

TEST(ShapeFit, OneShapeIsNotCutInPieces) {
  Superquadric truth;
  truth.size_m = Vector3(0.05, 0.03, 0.04);
  truth.epsilon = Eigen::Vector2d(0.6, 1.2);
  const ShapeFit fit = fitShape(testing::surfacePoints(truth, 400, 1), ShapeKind::kSuperquadrics);
  EXPECT_EQ(fit.primitives.size(), 1u);
  EXPECT_FALSE(fit.primitives.front().cavity);
}

// What the shape's figures are measured on: a solid's surface outside the cavity, and the
// cavity's inside the solid.
TEST(ShapeFit, ACavitysSurfaceCountsInsideTheSolidAndTheSolidsOutsideIt) {
  const testing::Cup cup;
  ShapeFit fit;
  fit.primitives = {Primitive::of(cup.body), Primitive::of(cup.hollow)};
  fit.primitives.back().cavity = true;
  const std::vector<Vector3> samples = fit.outerSurfaceSamples(4000);
  ASSERT_GT(samples.size(), 2000u);
  std::size_t on_hollow = 0;
  for (const Vector3& p : samples) {
    const bool hollow_wall = std::abs(radialDistance(cup.hollow, p)) < 1e-6;
    on_hollow += hollow_wall;
    if (hollow_wall) {
      EXPECT_LT(insideOutside(cup.body, p), 1.0) << p.transpose();
    } else {
      EXPECT_GE(insideOutside(cup.hollow, p), 1.0) << p.transpose();
    }
  }
  EXPECT_GT(on_hollow, samples.size() / 4);
  // No sample on the open top: the body's lid inside the hollow is gone.
  for (const Vector3& p : samples)
    EXPECT_FALSE(p.z() > 0.0999 && p.head<2>().norm() < 0.031) << p.transpose();
}

// The decomposition searches on a sample of the points; bad input anywhere is still refused,
// named as a single fit names it: a NaN the sample would skip, too few points, none.
TEST(ShapeFit, ADecompositionRefusesBadPointsItsSampleWouldSkip) {
  std::vector<Vector3> points = testing::Cup().contacts(2000, 0.0005, 5);
  ASSERT_GT(points.size(), 1000u);
  points[1].x() = std::numeric_limits<double>::quiet_NaN();
  const auto error = [](const std::vector<Vector3>& cloud) -> std::string {
    try {
      fitShape(cloud, ShapeKind::kSuperquadrics);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error(points).find("point 2 of " + std::to_string(points.size()) +
                               " has a coordinate that is not a finite number"),
            std::string::npos)
      << error(points);
  EXPECT_NE(error({points.begin() + 2, points.begin() + 12}).find("at least 11 points, the cloud has 10"),
            std::string::npos);
  EXPECT_NE(error({}).find("the cloud has 0"), std::string::npos);
}

// Contacts inside a cup's opening lie within any solid that fits its outside: the fit takes
// them as a cavity, which opens through the top where the contacts reach up near the rim.
TEST(ShapeFit, ACupsInsideIsACavityOpenAtTheTop) {
  const testing::Cup cup;
  const std::vector<Vector3> points = cup.contacts(1500, 0.0005, 3);
  ShapeFitOptions options;
  options.support = HalfSpace{Vector3::UnitZ(), 0.0};
  const ShapeFit fit = fitShape(points, ShapeKind::kSuperquadrics, options);
  const auto hollow = std::find_if(fit.primitives.begin(), fit.primitives.end(),
                                   [](const Primitive& primitive) { return primitive.cavity; });
  ASSERT_NE(hollow, fit.primitives.end()) << fit.primitives.size() << " parts, none a cavity";
  EXPECT_EQ(std::count_if(fit.primitives.begin(), fit.primitives.end(),
                          [](const Primitive& primitive) { return primitive.cavity; }),
            1);
  // Open: no surface of the fit spans the opening.
  for (const Vector3& p : fit.outerSurfaceSamples(20000))
    EXPECT_FALSE(p.z() > 0.09 && p.head<2>().norm() < 0.025) << p.transpose();
  const std::vector<Vector3> truth = cup.surface(10000, 9);
  EXPECT_GT(fScore(fit.outerSurfaceSamples(20000), truth, 0.003), 0.9);

  // A refit after a few more contacts, as the window's, keeps the cavity where it was: within
  // 1.5 mm of a 100 mm cup (its top follows the solid's, which a markedly closer fresh fit may
  // move by that much).
  options.previous = fit;
  std::vector<Vector3> more = points;
  for (const Vector3& p : cup.contacts(40, 0.0005, 4)) more.push_back(p);
  const ShapeFit refit = fitShape(more, ShapeKind::kSuperquadrics, options);
  const auto rehollow = std::find_if(refit.primitives.begin(), refit.primitives.end(),
                                     [](const Primitive& primitive) { return primitive.cavity; });
  ASSERT_NE(rehollow, refit.primitives.end());
  EXPECT_LT((rehollow->T_cloud_primitive.translation() - hollow->T_cloud_primitive.translation()).norm(),
            0.0015);
  EXPECT_LT((rehollow->size_m - hollow->size_m).cwiseAbs().maxCoeff(), 0.0015)
      << rehollow->size_m.transpose() << " after " << hollow->size_m.transpose();
}

}  // namespace
}  // namespace hx::shape
