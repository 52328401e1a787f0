// SPDX-License-Identifier: MIT
/// @file Analysis of a contact point cloud: the paper's PCA plane fit and the standard
/// deviation of the points to it (shape/plane_and_box.h), and, in simulation, the error
/// against the true touched geometry.
#pragma once

#include <string>
#include <vector>

#include "core/transform.h"
#include "shape/plane_and_box.h"

namespace hx::explore {

// The plane and the box are fits of the shape module; the analysis knows them by these names.
using shape::BoxFit;
using shape::fitPlane;
using shape::fitUprightBox;
using shape::PlaneFit;

/// A straight piece of the true touched geometry (a contour's edge, a box's edge).
struct Segment {
  Vector3 a = Vector3::Zero(), b = Vector3::Zero();
};

struct TruthError {
  double rms_m = 0.0, median_m = 0.0, max_m = 0.0;
  std::vector<double> distances_m;
};

/// The distance of every point to the nearest segment.
TruthError truthError(const std::vector<Vector3>& points_world, const std::vector<Segment>& geometry);

double distanceToSegment(const Vector3& p, const Segment& segment);

}  // namespace hx::explore
