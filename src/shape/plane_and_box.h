// SPDX-License-Identifier: MIT
/// @file The two fits the paper's objects need: the PCA plane of a printout on the table
/// (the paper's figure: the standard deviation of the points to it) and an upright box
/// standing on the table.
#pragma once

#include <string>
#include <vector>

#include "core/transform.h"

namespace hx::shape {

struct PlaneFit {
  bool valid = false;  ///< false for fewer than three points, collinear ones, or a non-finite one
  std::string reason;  ///< why there is no plane, when not valid
  Vector3 centroid = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();       ///< unit, oriented towards world +z (up from the table)
  double sigma_m = 0.0;                    ///< standard deviation of the point-to-plane distances
  std::vector<double> signed_distances_m;  ///< per point, positive above the plane
};

/// PCA: the plane through the centroid normal to the direction of least spread.
PlaneFit fitPlane(const std::vector<Vector3>& points_world);

/// An upright box fitted to points on its faces or edges: standing on the table (z = 0, world
/// z up), each face where the points near it are (docs/shapes.md, "The upright box").
struct BoxFit {
  bool valid = false;
  Vector3 centre = Vector3::Zero();   ///< of the footprint, on the table
  double yaw_rad = 0.0;               ///< of the longer side
  Vector3 edges_m = Vector3::Zero();  ///< longer side, shorter side, height
};
BoxFit fitUprightBox(const std::vector<Vector3>& points_world);

}  // namespace hx::shape
