// SPDX-License-Identifier: MIT
#include "shape/superquadric.h"

#include <numbers>

namespace hx::shape {
namespace {

Vector3 inShapeFrame(const Superquadric& sq, const Vector3& p_cloud) {
  return sq.T_cloud_sq.inverse() * p_cloud;
}

/// sign(c) |c|^e, the superellipse's power that keeps the quadrant.
double signedPower(double c, double e) { return std::copysign(std::pow(std::abs(c), e), c); }

double betaFunction(double a, double b) {
  return std::exp(std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b));
}

}  // namespace

double insideOutside(const Superquadric& sq, const Vector3& p_cloud) {
  const Vector3 p = inShapeFrame(sq, p_cloud);
  const double e1 = sq.epsilon[0], e2 = sq.epsilon[1];
  const double xy = std::pow(std::abs(p.x() / sq.size_m.x()), 2.0 / e2) +
                    std::pow(std::abs(p.y() / sq.size_m.y()), 2.0 / e2);
  return std::pow(xy, e2 / e1) + std::pow(std::abs(p.z() / sq.size_m.z()), 2.0 / e1);
}

double radialDistance(const Superquadric& sq, const Vector3& p_cloud) {
  const Vector3 p = inShapeFrame(sq, p_cloud);
  return radialDistanceInFrame(p.x(), p.y(), p.z(), sq.size_m.data(), sq.epsilon.data());
}

Vector3 projectRadially(const Superquadric& sq, const Vector3& p_cloud) {
  const Vector3 local = inShapeFrame(sq, p_cloud);
  // F scales as |p|^(2/e1) along a ray, so F^(-e1/2) is the factor that brings it to 1.
  const double f = insideOutside(sq, p_cloud);
  if (!(f > 0.0) || !std::isfinite(f)) return p_cloud;
  return sq.T_cloud_sq * (local * std::pow(f, -sq.epsilon[0] / 2.0));
}

double volume(const Superquadric& sq) {
  const double e1 = sq.epsilon[0], e2 = sq.epsilon[1];
  return 2.0 * sq.size_m.prod() * e1 * e2 * betaFunction(e1 / 2.0 + 1.0, e1) *
         betaFunction(e2 / 2.0, e2 / 2.0);
}

TriangleMesh surfaceMesh(const Superquadric& sq, int rings) {
  TriangleMesh mesh;
  const int segments = 2 * rings;
  const double e1 = sq.epsilon[0], e2 = sq.epsilon[1];
  const auto point = [&](double eta, double omega) {
    const double c = signedPower(std::cos(eta), e1);
    return sq.T_cloud_sq * Vector3(sq.size_m.x() * c * signedPower(std::cos(omega), e2),
                                   sq.size_m.y() * c * signedPower(std::sin(omega), e2),
                                   sq.size_m.z() * signedPower(std::sin(eta), e1));
  };
  // The poles once each, the rings between them.
  mesh.vertices.push_back(point(-std::numbers::pi / 2.0, 0.0));
  for (int ring = 1; ring < rings; ++ring) {
    const double eta = -std::numbers::pi / 2.0 + std::numbers::pi * ring / rings;
    for (int s = 0; s < segments; ++s)
      mesh.vertices.push_back(point(eta, -std::numbers::pi + 2.0 * std::numbers::pi * s / segments));
  }
  mesh.vertices.push_back(point(std::numbers::pi / 2.0, 0.0));
  const auto at = [&](int ring, int s) {
    return static_cast<std::uint32_t>(1 + (ring - 1) * segments + (s % segments));
  };
  const auto top = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.push_back({0, at(1, s + 1), at(1, s)});
    mesh.triangles.push_back({top, at(rings - 1, s), at(rings - 1, s + 1)});
    for (int ring = 1; ring + 1 < rings; ++ring) {
      mesh.triangles.push_back({at(ring, s), at(ring, s + 1), at(ring + 1, s + 1)});
      mesh.triangles.push_back({at(ring, s), at(ring + 1, s + 1), at(ring + 1, s)});
    }
  }
  return mesh;
}

}  // namespace hx::shape
