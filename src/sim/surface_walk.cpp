// SPDX-License-Identifier: MIT
#include "sim/surface_walk.h"

#include <algorithm>
#include <cmath>

namespace hx::sim {

namespace {

/// How far along the ray it meets triangle abc (Moller and Trumbore), if it does ahead.
std::optional<double> rayTriangle(const Vector3& a, const Vector3& b, const Vector3& c, const Vector3& origin,
                                  const Vector3& direction) {
  const Vector3 ab = b - a, ac = c - a;
  const Vector3 h = direction.cross(ac);
  const double det = ab.dot(h);
  if (std::abs(det) < 1e-15) return std::nullopt;
  const Vector3 s = origin - a;
  const double u = s.dot(h) / det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Vector3 q = s.cross(ab);
  const double v = direction.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double distance = ac.dot(q) / det;
  return distance > 0.0 ? std::optional<double>(distance) : std::nullopt;
}

}  // namespace

std::vector<double> rayHits(const TriangleMesh& surface, const Vector3& origin, const Vector3& direction) {
  std::vector<double> hits;
  for (const auto& t : surface.triangles) {
    if (const auto distance = rayTriangle(surface.vertices[t[0]], surface.vertices[t[1]],
                                          surface.vertices[t[2]], origin, direction))
      hits.push_back(*distance);
  }
  std::sort(hits.begin(), hits.end());
  return hits;
}

std::optional<SurfaceHit> firstHit(const TriangleMesh& surface, const Vector3& origin,
                                   const Vector3& direction, double max_distance_m) {
  const Vector3 d = direction.normalized();
  double nearest = max_distance_m;
  std::optional<SurfaceHit> hit;
  for (const auto& t : surface.triangles) {
    const Vector3 &a = surface.vertices[t[0]], &b = surface.vertices[t[1]], &c = surface.vertices[t[2]];
    const std::optional<double> distance = rayTriangle(a, b, c, origin, d);
    if (!distance || *distance >= nearest) continue;
    nearest = *distance;
    Vector3 normal = (b - a).cross(c - a).normalized();
    if (normal.dot(d) > 0.0) normal = -normal;
    hit = SurfaceHit{origin + nearest * d, normal};
  }
  return hit;
}

std::vector<Vector3> walkSurface(const TriangleMesh& surface, const SurfaceHit& start, const Vector3& along,
                                 double max_length_m, double step_m, double lowest_z_m, const Steer& steer) {
  std::vector<Vector3> path{start.p_world};
  SurfaceHit here = start;
  Vector3 heading = along;
  double walked = 0.0;
  while (walked < max_length_m) {
    if (steer) {
      const std::optional<Vector3> steered = steer(here, heading, walked);
      if (!steered) break;
      heading = *steered;
    }
    // The heading kept in the tangent plane: over a curved surface it turns with it.
    heading -= heading.dot(here.normal_world) * here.normal_world;
    if (heading.norm() < 1e-9) break;
    heading.normalize();
    const Vector3 ahead = here.p_world + step_m * heading;
    // Back onto the surface from a little outside, against the normal here; one facet's
    // normal is noisy, so the ray is cast from far enough out to meet the next facets.
    std::optional<SurfaceHit> next =
        firstHit(surface, ahead + 3.0 * step_m * here.normal_world, -here.normal_world, 6.0 * step_m);
    // Over a convex edge (a rim, a box's edge) the surface turns away: it is met again
    // coming back down and round from beyond the edge.
    if (!next)
      next = firstHit(surface, ahead + 3.0 * step_m * here.normal_world, -here.normal_world - heading,
                      6.0 * step_m);
    if (next && (next->p_world - here.p_world).norm() > 3.0 * step_m) next.reset();
    if (!next || next->p_world.z() < lowest_z_m) break;
    walked += (next->p_world - here.p_world).norm();
    path.push_back(next->p_world);
    here = *next;
  }
  return path;
}

}  // namespace hx::sim
