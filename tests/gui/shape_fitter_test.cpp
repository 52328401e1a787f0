// SPDX-License-Identifier: MIT
// The worker-thread shape fit: it stays busy until its result reaches the window's thread,
// and requests made meanwhile collapse into one fit of the newest points.
#include "shape_fitter.h"

#include <QElapsedTimer>
#include <QThreadPool>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/gui_test_support.h"

namespace hx::gui {
namespace {

// Points on a sphere of radius 40 mm, in rings, `count` of them.
std::vector<Vector3> ballPoints(std::size_t count) {
  std::vector<Vector3> p_world;
  for (std::size_t i = 0; i < count; ++i) {
    const double polar = std::acos(1.0 - 2.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(count));
    const double azimuth = static_cast<double>(i) * std::numbers::pi * (3.0 - std::sqrt(5.0));
    p_world.emplace_back(0.04 * std::sin(polar) * std::cos(azimuth),
                         0.04 * std::sin(polar) * std::sin(azimuth), 0.05 + 0.04 * std::cos(polar));
  }
  return p_world;
}

TEST(ShapeFitter, StaysBusyUntilItsResultIsDeliveredAndFitsTheNewestPointsLast) {
  testing::application();
  ShapeFitter fitter;
  std::vector<std::size_t> fitted_points;
  QObject::connect(&fitter, &ShapeFitter::fitted,
                   [&](const FittedShape& shape) { fitted_points.push_back(shape.points); });
  fitter.request(ballPoints(200), shape::ShapeKind::kSuperquadric);
  ASSERT_TRUE(fitter.busy());
  // The worker is done, but its result has not reached this thread: still busy, and what
  // is latest is not that fit yet.
  QThreadPool::globalInstance()->waitForDone();
  EXPECT_TRUE(fitter.busy());
  EXPECT_FALSE(fitter.latest());
  // Two more requests while it is in flight: only the newest is fitted after it.
  fitter.request(ballPoints(250), shape::ShapeKind::kSuperquadric);
  fitter.request(ballPoints(300), shape::ShapeKind::kSuperquadric);
  QElapsedTimer waited;
  waited.start();
  while (fitter.busy() && waited.elapsed() < 60000)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  ASSERT_FALSE(fitter.busy());
  EXPECT_EQ(fitted_points, (std::vector<std::size_t>{200, 300}));
  ASSERT_TRUE(fitter.latest() && fitter.latest()->fit) << fitter.latest()->error.toStdString();
  EXPECT_EQ(fitter.latest()->points, 300u);
  EXPECT_NEAR(fitter.latest()->fit->primitives.at(0).size_m.x(), 0.04, 1e-3);
}

// The fit of a complete cloud, afresh, is the fit from scratch that a session's report and
// `hx fit` give, while a refit starts from the fit before.
TEST(ShapeFitter, AFitAfreshIsTheFitFromScratch) {
  testing::application();
  ShapeFitter fitter;
  const auto fitted = [&] {
    QElapsedTimer waited;
    waited.start();
    while (fitter.busy() && waited.elapsed() < 60000)
      QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    EXPECT_TRUE(fitter.latest() && fitter.latest()->fit);
    return fitter.latest()->fit->primitives.at(0);
  };
  const auto same = [](const shape::Primitive& a, const shape::Primitive& b) {
    return a.size_m == b.size_m && a.epsilon == b.epsilon &&
           a.T_cloud_primitive.matrix() == b.T_cloud_primitive.matrix();
  };
  const shape::Primitive scratch =
      shape::fitShape(ballPoints(300), shape::ShapeKind::kSuperquadric).primitives.at(0);
  fitter.request(ballPoints(120), shape::ShapeKind::kSuperquadric);
  fitted();
  fitter.request(ballPoints(300), shape::ShapeKind::kSuperquadric);
  EXPECT_FALSE(same(fitted(), scratch)) << "a refit from the fit before is not the fit from scratch";
  fitter.request(ballPoints(300), shape::ShapeKind::kSuperquadric, {}, std::nullopt, true);
  EXPECT_TRUE(same(fitted(), scratch));
}

}  // namespace
}  // namespace hx::gui
