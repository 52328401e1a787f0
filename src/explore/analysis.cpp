// SPDX-License-Identifier: MIT
#include "explore/analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hx::explore {

double distanceToSegment(const Vector3& p, const Segment& segment) {
  const Vector3 d = segment.b - segment.a;
  const double length_squared = d.squaredNorm();
  const double t = length_squared > 0 ? std::clamp((p - segment.a).dot(d) / length_squared, 0.0, 1.0) : 0.0;
  return (segment.a + t * d - p).norm();
}

TruthError truthError(const std::vector<Vector3>& points, const std::vector<Segment>& geometry) {
  TruthError error;
  if (points.empty() || geometry.empty()) return error;
  double sum_squares = 0.0;
  for (const Vector3& p : points) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Segment& segment : geometry) nearest = std::min(nearest, distanceToSegment(p, segment));
    error.distances_m.push_back(nearest);
    sum_squares += nearest * nearest;
    error.max_m = std::max(error.max_m, nearest);
  }
  error.rms_m = std::sqrt(sum_squares / static_cast<double>(points.size()));
  std::vector<double> sorted = error.distances_m;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  error.median_m = sorted[sorted.size() / 2];
  return error;
}

}  // namespace hx::explore
