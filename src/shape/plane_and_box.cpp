// SPDX-License-Identifier: MIT
#include "shape/plane_and_box.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/units.h"

namespace hx::shape {

PlaneFit fitPlane(const std::vector<Vector3>& points) {
  PlaneFit fit;
  if (points.size() < 3) {
    fit.reason = "fewer than three points";
    return fit;
  }
  // A NaN would pass every test below and give a "plane" of NaN: no fit sees one.
  if (!std::all_of(points.begin(), points.end(), [](const Vector3& p) { return p.allFinite(); })) {
    fit.reason = "a point has no finite coordinates";
    return fit;
  }
  for (const Vector3& p : points) fit.centroid += p;
  fit.centroid /= static_cast<double>(points.size());
  Matrix3 scatter = Matrix3::Zero();
  for (const Vector3& p : points) scatter += (p - fit.centroid) * (p - fit.centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix3> solver(scatter);
  // Collinear points span no plane: the two largest spreads must both be there.
  if (solver.eigenvalues()[1] <= 1e-12 * std::max(1.0, solver.eigenvalues()[2])) {
    fit.reason = "the points lie on a line";
    return fit;
  }
  fit.normal = solver.eigenvectors().col(0).normalized();
  if (fit.normal.z() < 0) fit.normal = -fit.normal;
  double sum = 0.0, sum_squares = 0.0;
  for (const Vector3& p : points) {
    const double d = fit.normal.dot(p - fit.centroid);
    fit.signed_distances_m.push_back(d);
    sum += d;
    sum_squares += d * d;
  }
  const double n = static_cast<double>(points.size());
  fit.sigma_m = std::sqrt(std::max(0.0, sum_squares / n - (sum / n) * (sum / n)));
  fit.valid = true;
  return fit;
}

BoxFit fitUprightBox(const std::vector<Vector3>& points) {
  BoxFit box;
  if (points.size() < 8) return box;
  // The footprint is the smallest-area rectangle around the points seen from above; search
  // its yaw over a quarter turn, then refine around the best.
  const auto areaAt = [&](double yaw, double& u0, double& u1, double& v0, double& v1) {
    const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), v(-std::sin(yaw), std::cos(yaw));
    u0 = v0 = 1e9;
    u1 = v1 = -1e9;
    for (const Vector3& p : points) {
      u0 = std::min(u0, p.head<2>().dot(u));
      u1 = std::max(u1, p.head<2>().dot(u));
      v0 = std::min(v0, p.head<2>().dot(v));
      v1 = std::max(v1, p.head<2>().dot(v));
    }
    return (u1 - u0) * (v1 - v0);
  };
  double best_yaw = 0.0, best_area = std::numeric_limits<double>::infinity();
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
  for (double step : {degToRad(1.0), degToRad(0.02)}) {
    const double from = step > degToRad(0.5) ? 0.0 : best_yaw - degToRad(1.0);
    const double to = step > degToRad(0.5) ? degToRad(90.0) : best_yaw + degToRad(1.0);
    for (double yaw = from; yaw <= to; yaw += step) {
      const double area = areaAt(yaw, u0, u1, v0, v1);
      if (area < best_area) {
        best_area = area;
        best_yaw = yaw;
      }
    }
  }
  areaAt(best_yaw, u0, u1, v0, v1);
  double top = -1e9;
  for (const Vector3& p : points) top = std::max(top, p.z());
  const Eigen::Vector2d u(std::cos(best_yaw), std::sin(best_yaw)), v(-std::sin(best_yaw), std::cos(best_yaw));
  const Eigen::Vector2d centre = 0.5 * (u0 + u1) * u + 0.5 * (v0 + v1) * v;
  box.centre = Vector3(centre.x(), centre.y(), 0.0);
  const bool u_longer = (u1 - u0) >= (v1 - v0);
  box.yaw_rad = u_longer ? best_yaw : best_yaw + std::numbers::pi / 2.0;
  // The box stands on the table: its base is z = 0.
  box.edges_m = Vector3(std::max(u1 - u0, v1 - v0), std::min(u1 - u0, v1 - v0), top);
  box.valid = true;
  return box;
}

}  // namespace hx::shape
