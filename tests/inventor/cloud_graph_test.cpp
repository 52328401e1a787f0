// SPDX-License-Identifier: MIT
#include "inventor/cloud_graph.h"

#include <Inventor/SoPath.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoPointSet.h>
#include <Inventor/nodes/SoSwitch.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hx::inventor {
namespace {

// The first node of a type in the graph, depth first.
template <typename Node>
Node* findNode(SoNode* root) {
  SoSearchAction search;
  search.setType(Node::getClassTypeId());
  search.setInterest(SoSearchAction::FIRST);
  search.apply(root);
  return search.getPath() != nullptr ? static_cast<Node*>(search.getPath()->getTail()) : nullptr;
}

TEST(CloudGraph, AppendsInPlaceUpTo100kPointsWithTheirColours) {
  CloudGraph graph;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coordinate(-0.2, 0.2);
  std::vector<Vector3> all;
  for (int batch = 0; batch < 100; ++batch) {
    std::vector<Vector3> points;
    std::vector<Rgb> colours;
    for (int i = 0; i < 1000; ++i) {
      points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
      colours.emplace_back(static_cast<float>(batch) / 100.0f, 0.5f, 0.25f);
    }
    graph.append(points, colours);
    all.insert(all.end(), points.begin(), points.end());
  }
  ASSERT_EQ(graph.size(), 100000u);
  auto* coordinates = findNode<SoCoordinate3>(graph.root());
  auto* material = findNode<SoMaterial>(graph.root());
  ASSERT_NE(coordinates, nullptr);
  auto* point_set = findNode<SoPointSet>(graph.root());
  ASSERT_EQ(point_set->numPoints.getValue(), 100000) << "every point drawn, no more";
  ASSERT_GE(coordinates->point.getNum(), 100000);
  ASSERT_GE(material->diffuseColor.getNum(), 100000);
  for (std::size_t i : {std::size_t{0}, std::size_t{999}, std::size_t{54321}, std::size_t{99999}}) {
    const SbVec3f p = coordinates->point[static_cast<int>(i)];
    EXPECT_NEAR(p[0], all[i].x(), 1e-6);
    EXPECT_NEAR(p[2], all[i].z(), 1e-6);
    EXPECT_NEAR(material->diffuseColor[static_cast<int>(i)][0],
                static_cast<float>(i - i % 1000) / 1000.0f / 100.0f, 1e-6);
  }
  graph.reset({Vector3(1, 2, 3)}, {Rgb(1, 0, 0)});
  EXPECT_EQ(graph.size(), 1u);
  EXPECT_EQ(point_set->numPoints.getValue(), 1);
  EXPECT_NEAR(coordinates->point[0][1], 2.0f, 1e-6f);
  EXPECT_THROW(graph.recolour({}), std::invalid_argument);
}

TEST(CloudGraph, ThePlaneCoversThePointsAndCanBeHidden) {
  CloudGraph graph;
  EXPECT_FALSE(graph.planeShown());
  const std::vector<Vector3> points{{0.0, 0.0, 0.0}, {0.2, 0.0, 0.0}, {0.2, 0.1, 0.0}, {0.05, 0.1, 0.0}};
  const PlaneShape plane =
      planeOver(points, Vector3(0.1125, 0.05, 0.0), Vector3::UnitZ(), 0.01, "sigma 1.0 mm");
  EXPECT_NEAR(plane.half_u, 0.11, 1e-9);
  EXPECT_NEAR(plane.half_v, 0.06, 1e-9);
  EXPECT_NEAR(plane.centroid.x(), 0.1, 1e-9) << "centred on the extent";
  EXPECT_NEAR(plane.u.dot(Vector3::UnitZ()), 0.0, 1e-12);
  graph.showPlane(plane);
  EXPECT_TRUE(graph.planeShown());
  graph.setPlaneVisible(false);
  EXPECT_FALSE(graph.planeShown());
  graph.setPlaneVisible(true);
  EXPECT_TRUE(graph.planeShown()) << "hiding keeps the plane";
  graph.showPlane(std::nullopt);
  EXPECT_FALSE(graph.planeShown());
  graph.setPlaneVisible(true);
  EXPECT_FALSE(graph.planeShown()) << "no plane to show";
}

TEST(CloudGraph, TheFittedBoxHasItsEdgesWhereTheFitSays) {
  CloudGraph graph;
  EXPECT_FALSE(graph.boxShown());
  graph.showBox(BoxShape{Vector3(0.1, 0.05, 0.0), M_PI / 2.0, Vector3(0.16, 0.07, 0.125)});
  ASSERT_TRUE(graph.boxShown());
  SoSearchAction search;
  search.setName("fitted_box");
  search.apply(graph.root());
  ASSERT_NE(search.getPath(), nullptr);
  auto* corners = findNode<SoCoordinate3>(search.getPath()->getTail());
  ASSERT_NE(corners, nullptr);
  ASSERT_EQ(corners->point.getNum(), 8);
  // Yawed by 90 degrees: the long side runs along world y.
  const SbVec3f a = corners->point[0], b = corners->point[1], top = corners->point[4];
  EXPECT_NEAR(std::abs(b[1] - a[1]), 0.16, 1e-6);
  EXPECT_NEAR(std::abs(b[0] - a[0]), 0.0, 1e-6);
  EXPECT_NEAR(a[2], 0.0, 1e-7);
  EXPECT_NEAR(top[2], 0.125, 1e-6);
  graph.showBox(std::nullopt);
  EXPECT_FALSE(graph.boxShown());
}

// The selection's projection against a pinhole model written out by hand.
TEST(ScreenSelection, AgreesWithAPinholeProjection) {
  ensureCoinInitialized();
  auto camera = makeNode<SoPerspectiveCamera>();
  camera->position.setValue(0.0f, 0.0f, 1.0f);  // looking down -z
  camera->heightAngle = static_cast<float>(M_PI / 3.0);
  camera->nearDistance = 0.01f;
  camera->farDistance = 10.0f;
  const float aspect = 1.5f;
  const SbViewVolume view = camera->getViewVolume(aspect);

  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> lateral(-0.8, 0.8), depth(-1.0, 1.9);
  std::vector<Vector3> points;
  for (int i = 0; i < 2000; ++i) points.emplace_back(lateral(rng), lateral(rng), depth(rng));
  const SbBox2f region(0.3f, 0.4f, 0.6f, 0.9f);
  const std::vector<std::size_t> selected = pointsInRegion(view, points, region);

  const double tan_half = std::tan(M_PI / 6.0);
  std::vector<std::size_t> expected;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double distance = 1.0 - points[i].z();  // in front of the camera when positive
    if (distance <= 0.0) continue;
    const double x = 0.5 + points[i].x() / distance / (2.0 * tan_half * aspect);
    const double y = 0.5 + points[i].y() / distance / (2.0 * tan_half);
    if (x >= 0.3 && x <= 0.6 && y >= 0.4 && y <= 0.9) expected.push_back(i);
  }
  ASSERT_GT(expected.size(), 50u);
  // Points exactly on the border may go either way in float; there are none in practice.
  EXPECT_EQ(selected, expected);

  // The point nearest the centre of the screen is the one closest to the optical axis.
  const auto nearest = pointNear(view, points, SbVec2f(0.5f, 0.5f), 0.05f, aspect);
  ASSERT_TRUE(nearest.has_value());
  double best = 1e9;
  std::size_t best_index = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double distance = 1.0 - points[i].z();
    if (distance <= 0.0) continue;
    const double off = std::hypot(points[i].x(), points[i].y()) / distance;
    if (off < best) best = off, best_index = i;
  }
  EXPECT_EQ(*nearest, best_index);
  EXPECT_FALSE(pointNear(view, {Vector3(0.0, 0.0, 2.0)}, SbVec2f(0.5f, 0.5f), 0.05f, aspect))
      << "behind the camera";
}

}  // namespace
}  // namespace hx::inventor
