// SPDX-License-Identifier: MIT
/// @file Superquadrics (superellipsoids) as Barr and Solina write them: semi-axes a1, a2, a3
/// along the shape's own x, y, z and two exponents, e1 shaping it along z and e2 around z.
/// In its own frame the surface is the set where the inside-outside function
///   F(x, y, z) = ((x/a1)^(2/e2) + (y/a2)^(2/e2))^(e2/e1) + (z/a3)^(2/e1)
/// is 1; F < 1 inside. e = 1 gives an ellipsoid, e -> 0 a box, e = 2 a double cone (octahedron).
#pragma once

#include <cmath>

#include "core/transform.h"
#include "core/triangle_mesh.h"

namespace hx::shape {

struct Superquadric {
  Vector3 size_m = Vector3::Ones();                   ///< semi-axes a1, a2, a3
  Eigen::Vector2d epsilon = Eigen::Vector2d::Ones();  ///< e1 (along z), e2 (around z)
  Transform3 T_cloud_sq = Transform3::Identity();     ///< the shape's frame in the cloud's
};

/// The radial distance of a point given in the shape's frame: how far along the ray from the
/// centre through the point the surface is, signed (positive outside). It is the distance EMS
/// and Solina's radial fit use: exact for a sphere, close to the Euclidean one near the
/// surface. Written once for doubles and for the fit's automatic derivatives: it works in
/// logarithms, since (x/a)^(2/e) overflows for far points and small e.
template <typename T>
T radialDistanceInFrame(const T& x, const T& y, const T& z, const T* size, const T* epsilon) {
  using std::exp;
  using std::log;
  using std::sqrt;
  // |v| floored a little above zero: a point on an axis keeps a finite logarithm and derivative.
  const T floor_squared(1e-24);
  const auto log_abs = [&](const T& v) { return T(0.5) * log(v * v + floor_squared); };
  const auto log_sum_exp = [](const T& a, const T& b) {
    const T larger = a > b ? a : b;
    return larger + log(exp(a - larger) + exp(b - larger));
  };
  const T e1 = epsilon[0], e2 = epsilon[1];
  const T log_x = T(2.0) / e2 * (log_abs(x) - log(size[0]));
  const T log_y = T(2.0) / e2 * (log_abs(y) - log(size[1]));
  const T log_z = T(2.0) / e1 * (log_abs(z) - log(size[2]));
  const T log_f = log_sum_exp(e2 / e1 * log_sum_exp(log_x, log_y), log_z);
  const T radius = sqrt(x * x + y * y + z * z + floor_squared);
  return radius * (T(1.0) - exp(-e1 / T(2.0) * log_f));
}

/// F of a point in the cloud's frame (1 on the surface, below 1 inside).
double insideOutside(const Superquadric& sq, const Vector3& p_cloud);
/// The signed radial distance of a point in the cloud's frame (metres, positive outside).
double radialDistance(const Superquadric& sq, const Vector3& p_cloud);
/// The volume enclosed (Jaklic, Leonardis and Solina's closed form with beta functions).
double volume(const Superquadric& sq);

/// The surface as triangles in the cloud's frame, from the spherical product of two
/// superellipses: `rings` steps of latitude, twice as many of longitude.
TriangleMesh surfaceMesh(const Superquadric& sq, int rings = 48);

/// The point of the surface on the ray from the centre through `p_cloud` (the radial
/// projection: a point of a mesh facet moved out onto the true surface).
Vector3 projectRadially(const Superquadric& sq, const Vector3& p_cloud);

}  // namespace hx::shape
