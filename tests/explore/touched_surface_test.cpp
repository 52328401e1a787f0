// SPDX-License-Identifier: MIT
// A mug explored by the simulated person: what its contacts say of its surface is near the
// true surface and certain where it was touched, and unknown where it was not.
#include "explore/touched_surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/data_paths.h"
#include "shape/nearest_points.h"
#include "shape/surface_metrics.h"
#include "sim/simulated_exploration.h"
#include "surface/iso_surface.h"

namespace hx::explore {
namespace {

TEST(TouchedSurface, AMugsContactsMakeASurfaceNearTheTrueOneCertainWhereTouchedUnknownElsewhere) {
  const sim::Scenario scenario = sim::readScenario(modelFile("scenarios/mug.yaml"));
  sim::SimulatedExploration exploration(scenario, Method::kBest, 1);
  TouchedSurface touched(exploration.session().model());
  int steps = 0;
  // The first 15 s of its minute: the calibration's touches, then part of the mug.
  while (exploration.elapsed_s() < 15.0 && exploration.step()) {
    if (++steps % 10 == 0) touched.update(exploration.session());
  }
  touched.update(exploration.session());
  const std::vector<ContactPoint>& contacts = exploration.session().contacts();
  ASSERT_GT(contacts.size(), 50u);
  EXPECT_EQ(touched.contactsTaken(), contacts.size());
  EXPECT_GT(touched.freeSpaceTaken(), 50u);

  std::vector<Vector3> touched_points;
  for (const ContactPoint& contact : contacts) touched_points.push_back(contact.p_world);
  const shape::NearestPoints nearest_contact(touched_points);
  const std::vector<Vector3> truth = shape::sampleSurface(exploration.truth()->surface, 3000, 7);
  const double prior_sd = touched.surface().options().prior_sd_m;
  std::vector<double> f_near;  // |f| on the true surface within 3 mm of a contact
  int far = 0;
  for (const Vector3& p : truth) {
    const double to_contact = nearest_contact.distance(p);
    const surface::SurfacePrediction f = touched.surface().predict(p);
    if (to_contact < 0.003) {
      f_near.push_back(std::abs(f.mean_m));
      EXPECT_LT(f.sd_m(), 0.5 * prior_sd) << "touched within 3 mm, yet unknown";
    } else if (to_contact > 0.03) {
      ++far;
      EXPECT_GT(f.sd_m(), 0.8 * prior_sd) << "3 cm from every contact, yet known";
    }
  }
  ASSERT_GT(f_near.size(), 30u);
  std::sort(f_near.begin(), f_near.end());
  // The contacts' own errors are 2 to 3 mm; the wall's other side is a few mm away.
  EXPECT_LT(f_near[f_near.size() / 2], 0.002) << "median |f| where touched";
  EXPECT_LT(f_near[9 * f_near.size() / 10], 0.004) << "90th percentile of |f| where touched";
  EXPECT_GT(far, 30) << "15 s leave part of the mug untouched";

  // The mesh of the mean: near the true surface where it is drawn.
  Vector3 low = touched_points.front(), high = low;
  for (const Vector3& p : touched_points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  low -= Vector3::Constant(0.02);
  high += Vector3::Constant(0.02);
  const double spacing = (high - low).maxCoeff() / 47.0;
  surface::ScalarGrid grid = surface::ScalarGrid::over(
      low, spacing,
      {static_cast<int>((high - low).x() / spacing) + 2, static_cast<int>((high - low).y() / spacing) + 2,
       static_cast<int>((high - low).z() / spacing) + 2});
  touched.surface().sampleMean(grid);
  const TriangleMesh mesh = surface::isoSurface(grid);
  ASSERT_GT(mesh.vertices.size(), 100u);
  const shape::NearestPoints nearest_truth(shape::sampleSurface(exploration.truth()->surface, 20000, 3));
  std::vector<double> distances;
  for (const Vector3& v : mesh.vertices) distances.push_back(nearest_truth.distance(v));
  std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
  EXPECT_LT(distances[distances.size() / 2], 0.004) << "the mesh's median distance to the true surface";
}

// A printout's strokes are lines: the contacts cannot say which way is up about them, the
// fingertip's end can. Over the grid the mean is positive above the table and negative below.
TEST(TouchedSurface, TheNormalsOfAPrintoutsStrokesFaceUp) {
  const sim::Scenario scenario = sim::readScenario(modelFile("scenarios/grid.yaml"));
  sim::SimulatedExploration exploration(scenario, Method::kBest, 1);
  TouchedSurface touched(exploration.session().model());
  while (exploration.elapsed_s() < 15.0 && exploration.step()) touched.update(exploration.session());
  const std::vector<ContactPoint>& contacts = exploration.session().contacts();
  ASSERT_GT(contacts.size(), 500u);
  int checked = 0, above = 0, below = 0;
  for (std::size_t i = 0; i < contacts.size(); i += 10) {
    ++checked;
    above += touched.surface().predict(contacts[i].p_world + Vector3(0.0, 0.0, 0.005)).mean_m > 0.0;
    below += touched.surface().predict(contacts[i].p_world - Vector3(0.0, 0.0, 0.005)).mean_m < 0.0;
  }
  EXPECT_GE(above, 0.95 * checked);
  EXPECT_GE(below, 0.95 * checked);
}

}  // namespace
}  // namespace hx::explore
