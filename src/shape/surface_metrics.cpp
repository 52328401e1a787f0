// SPDX-License-Identifier: MIT
#include "shape/surface_metrics.h"

#include <algorithm>
#include <limits>
#include <random>

#include "shape/nearest_points.h"

namespace hx::shape {
namespace {

double meanNearest(const std::vector<Vector3>& from, const NearestPoints& to) {
  double sum = 0.0;
  for (const Vector3& p : from) sum += to.distance(p);
  return sum / static_cast<double>(from.size());
}

double shareWithin(const std::vector<Vector3>& from, const NearestPoints& to, double tolerance_m) {
  if (from.empty()) return 0.0;
  const auto within = std::count_if(from.begin(), from.end(),
                                    [&](const Vector3& p) { return to.distance(p) <= tolerance_m; });
  return static_cast<double>(within) / static_cast<double>(from.size());
}

}  // namespace

std::vector<Vector3> sampleSurface(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  std::vector<double> cumulative_area;
  cumulative_area.reserve(mesh.triangles.size());
  double total = 0.0;
  for (const auto& t : mesh.triangles) {
    total +=
        0.5 *
        (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
    cumulative_area.push_back(total);
  }
  std::vector<Vector3> samples;
  if (total <= 0.0) return samples;
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  samples.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto found =
        std::lower_bound(cumulative_area.begin(), cumulative_area.end(), uniform(random) * total);
    const auto& t = mesh.triangles[static_cast<std::size_t>(std::min<std::ptrdiff_t>(
        found - cumulative_area.begin(), static_cast<std::ptrdiff_t>(mesh.triangles.size()) - 1))];
    // Uniform in the triangle: the square root folds the unit square onto it evenly.
    const double r1 = std::sqrt(uniform(random)), r2 = uniform(random);
    samples.push_back((1.0 - r1) * mesh.vertices[t[0]] + r1 * (1.0 - r2) * mesh.vertices[t[1]] +
                      r1 * r2 * mesh.vertices[t[2]]);
  }
  return samples;
}

double chamferDistance(const std::vector<Vector3>& a, const std::vector<Vector3>& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  return 0.5 * (meanNearest(a, NearestPoints(b)) + meanNearest(b, NearestPoints(a)));
}

double chamferDistance(const TriangleMesh& a, const TriangleMesh& b, std::size_t samples) {
  const NearestPoints dense_a(sampleSurface(a, 40 * samples, 11)),
      dense_b(sampleSurface(b, 40 * samples, 12));
  if (dense_a.size() == 0 || dense_b.size() == 0) return std::numeric_limits<double>::infinity();
  return 0.5 * (meanNearest(sampleSurface(a, samples, 13), dense_b) +
                meanNearest(sampleSurface(b, samples, 14), dense_a));
}

double fScore(const std::vector<Vector3>& fitted, const std::vector<Vector3>& truth, double tolerance_m) {
  if (fitted.empty() || truth.empty()) return 0.0;
  const double precision = shareWithin(fitted, NearestPoints(truth), tolerance_m);
  const double recall = shareWithin(truth, NearestPoints(fitted), tolerance_m);
  return precision + recall > 0.0 ? 2.0 * precision * recall / (precision + recall) : 0.0;
}

double coverage(const std::vector<Vector3>& truth, const std::vector<Vector3>& contacts, double tolerance_m) {
  return shareWithin(truth, NearestPoints(contacts), tolerance_m);
}

}  // namespace hx::shape
