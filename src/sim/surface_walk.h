// SPDX-License-Identifier: MIT
/// @file A fingertip finding and following a true surface by feel: rays cast onto the
/// object's mesh, and a walk along it that stays on it step by step.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "core/transform.h"
#include "core/triangle_mesh.h"

namespace hx::sim {

/// Where a ray from `origin` along `direction` meets the surface, nearest first (Moller and
/// Trumbore's ray-triangle test): the distances along the ray.
std::vector<double> rayHits(const TriangleMesh& surface, const Vector3& origin, const Vector3& direction);

/// Where a ray first meets the surface, and the surface's normal there, turned against the ray.
struct SurfaceHit {
  Vector3 p_world = Vector3::Zero();
  Vector3 normal_world = Vector3::UnitZ();
};
std::optional<SurfaceHit> firstHit(const TriangleMesh& surface, const Vector3& origin,
                                   const Vector3& direction, double max_distance_m);

/// How a walk goes on: before each step, `steer(here, heading, walked)` gives the heading to
/// take (in the tangent plane at `here`), or nothing to end the walk there.
using Steer =
    std::function<std::optional<Vector3>(const SurfaceHit& here, const Vector3& heading, double walked)>;

/// A walk over the surface from `start` heading `along`: each step of `step_m` goes along the
/// surface's tangent plane, then back onto the surface from a little outside it. It ends at
/// `max_length_m`, where the surface falls away (an edge the next step does not find within
/// three steps), below `lowest_z_m`, or where `steer` ends it.
std::vector<Vector3> walkSurface(const TriangleMesh& surface, const SurfaceHit& start, const Vector3& along,
                                 double max_length_m, double step_m, double lowest_z_m,
                                 const Steer& steer = {});

}  // namespace hx::sim
