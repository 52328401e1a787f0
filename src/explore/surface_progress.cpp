// SPDX-License-Identifier: MIT
#include "explore/surface_progress.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "shape/nearest_points.h"
#include "shape/surface_metrics.h"
#include "surface/iso_surface.h"

namespace hx::explore {

namespace {

constexpr double kTolerance_m = 0.005;
constexpr std::size_t kSamples = 6000;
/// Below this, the true surface stands on the table.
constexpr double kOnTable_m = 0.002;

}  // namespace

TriangleMesh touchedSurfaceMesh(const surface::GpSurface& surface, const std::vector<Vector3>& contacts,
                                double spacing_m, double margin_m) {
  if (contacts.empty()) return {};
  Vector3 low = contacts.front(), high = low;
  for (const Vector3& p : contacts) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  low -= Vector3::Constant(margin_m);
  high += Vector3::Constant(margin_m);
  std::array<int, 3> size{};
  for (int axis = 0; axis < 3; ++axis)
    size[axis] = static_cast<int>(std::ceil((high[axis] - low[axis]) / spacing_m)) + 1;
  surface::ScalarGrid grid = surface::ScalarGrid::over(low, spacing_m, size);
  surface.sampleMean(grid);
  return surface::isoSurface(grid);
}

SurfaceProgress surfaceProgress(const ExplorationSession& session, const TriangleMesh& truth,
                                const TouchedSurfaceOptions& options) {
  SurfaceProgress progress;
  progress.touches = session.counters().touches;
  std::vector<Vector3> truth_samples;
  for (const Vector3& p : shape::sampleSurface(truth, kSamples, 2))
    if (p.z() > kOnTable_m) truth_samples.push_back(p);
  const std::vector<ContactPoint>& contacts = session.contacts();
  const std::vector<FreeSpacePoint>& free_space = session.freeSpace();
  if (contacts.empty() || truth_samples.empty()) return progress;
  const shape::NearestPoints truth_nearest(truth_samples);

  TouchedSurface touched(session.model(), options);
  std::vector<Vector3> points;
  std::size_t free_end = 0;
  const auto measure = [&](long long touch) {
    const TriangleMesh mesh = touchedSurfaceMesh(touched.surface(), points);
    SurfaceProgress::Step step{touch, 0.0, 0.0};
    const std::vector<Vector3> mesh_samples = shape::sampleSurface(mesh, kSamples, 1);
    if (mesh_samples.empty()) {
      step.chamfer_m = std::numeric_limits<double>::infinity();
    } else {
      const shape::NearestPoints mesh_nearest(mesh_samples);
      double to_truth = 0.0, to_mesh = 0.0;
      std::size_t precise = 0, recalled = 0;
      for (const Vector3& p : mesh_samples) {
        const double d = truth_nearest.distance(p);
        to_truth += d;
        precise += d <= kTolerance_m;
      }
      for (const Vector3& p : truth_samples) {
        const double d = mesh_nearest.distance(p);
        to_mesh += d;
        recalled += d <= kTolerance_m;
      }
      step.chamfer_m = 0.5 * (to_truth / static_cast<double>(mesh_samples.size()) +
                              to_mesh / static_cast<double>(truth_samples.size()));
      const double precision = static_cast<double>(precise) / static_cast<double>(mesh_samples.size());
      const double recall = static_cast<double>(recalled) / static_cast<double>(truth_samples.size());
      step.f_score_5mm = precision + recall > 0.0 ? 2.0 * precision * recall / (precision + recall) : 0.0;
    }
    progress.steps.push_back(step);
    if (!progress.touches_to_chamfer_5mm && step.chamfer_m <= kTolerance_m)
      progress.touches_to_chamfer_5mm = touch;
    if (!progress.touches_to_f90_5mm && step.f_score_5mm >= 0.9) progress.touches_to_f90_5mm = touch;
  };
  // Each touch's contacts, and the free space up to its last, then the surface measured.
  std::size_t next = 0;
  long long touch = 0;  // touches so far; two fingers' touches may overlap in time
  while (next < contacts.size()) {
    touch = std::max(touch, contacts[next].touch);
    std::size_t end = next;
    while (end < contacts.size() && contacts[end].touch <= touch) ++end;
    for (std::size_t i = next; i < end; ++i) points.push_back(contacts[i].p_world);
    const Timestamp until = contacts[end - 1].time;
    while (free_end < free_space.size() && free_space[free_end].time <= until) ++free_end;
    touched.update(session, end, free_end);
    next = end;
    const bool last = next == contacts.size();
    if (!last && progress.touches_to_chamfer_5mm && progress.touches_to_f90_5mm) continue;
    if (last) touched.update(session);
    measure(touch);
  }
  progress.chamfer_m = progress.steps.back().chamfer_m;
  progress.f_score_5mm = progress.steps.back().f_score_5mm;
  return progress;
}

}  // namespace hx::explore
