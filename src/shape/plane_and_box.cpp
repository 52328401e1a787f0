// SPDX-License-Identifier: MIT
#include "shape/plane_and_box.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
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

namespace {

/// The value below which a `share` of `values` lies (reorders them).
double quantile(std::vector<double>& values, double share) {
  const auto at =
      values.begin() + static_cast<std::ptrdiff_t>(share * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

/// A rectangle on the table: the yaw of its first side and its extent along that side (u) and
/// across it (v).
struct Footprint {
  double yaw = 0.0, u0 = 0.0, u1 = 0.0, v0 = 0.0, v1 = 0.0;
  Eigen::Vector2d u() const { return {std::cos(yaw), std::sin(yaw)}; }
  Eigen::Vector2d v() const { return {-std::sin(yaw), std::cos(yaw)}; }
};

constexpr double kStray = 0.02;

/// The smallest-area rectangle around all but the outermost 2 % of the points on each side,
/// seen from above.
Footprint trimmedFootprint(const std::vector<Vector3>& points) {
  std::vector<double> us(points.size()), vs(points.size());
  const auto around = [&](double yaw) {
    Footprint f{yaw};
    for (std::size_t i = 0; i < points.size(); ++i) {
      us[i] = points[i].head<2>().dot(f.u());
      vs[i] = points[i].head<2>().dot(f.v());
    }
    f.u0 = quantile(us, kStray);
    f.u1 = quantile(us, 1.0 - kStray);
    f.v0 = quantile(vs, kStray);
    f.v1 = quantile(vs, 1.0 - kStray);
    return f;
  };
  const auto area = [](const Footprint& f) { return (f.u1 - f.u0) * (f.v1 - f.v0); };
  // Its yaw searched over a quarter turn, then refined around the best.
  Footprint best = around(0.0);
  for (double step : {degToRad(1.0), degToRad(0.02)}) {
    const double from = step > degToRad(0.5) ? 0.0 : best.yaw - degToRad(1.0);
    const double to = step > degToRad(0.5) ? degToRad(90.0) : best.yaw + degToRad(1.0);
    for (double yaw = from; yaw <= to; yaw += step) {
      const Footprint f = around(yaw);
      if (area(f) < area(best)) best = f;
    }
  }
  return best;
}

}  // namespace

BoxFit fitUprightBox(const std::vector<Vector3>& points) {
  BoxFit box;
  if (points.size() < 8) return box;
  // The rectangle around the points is where their worst errors lie, not where the faces are.
  // It only starts the fit, which then moves each face to the weighted mean of the points near
  // it, and turns the footprint by the sides' pooled slope, until it settles.
  const Footprint around = trimmedFootprint(points);
  std::vector<double> heights;
  heights.reserve(points.size());
  for (const Vector3& p : points) heights.push_back(p.z());
  const double top_around = quantile(heights, 1.0 - kStray);
  Footprint f = around;
  double top = top_around;
  for (int iteration = 0; iteration < 50; ++iteration) {
    // Faces: u0, u1, v0, v1, the top. Each point counts on every face near it, weighted by a
    // Gaussian of its distance in a window set by the points' scatter about the box, and not
    // at all beyond three of it. Not only on the nearest face: a rim's points are on the top
    // and on a side, and sorting them to one would favour the faces where they are now. The
    // weights keep the ends of the neighbouring faces, a few millimetres off, from pulling.
    std::vector<std::array<double, 5>> distances;
    distances.reserve(points.size());
    std::vector<double> nearest;
    nearest.reserve(points.size());
    std::vector<Eigen::Vector2d> uv;
    uv.reserve(points.size());
    for (const Vector3& p : points) {
      const double u = p.head<2>().dot(f.u()), v = p.head<2>().dot(f.v());
      uv.emplace_back(u, v);
      distances.push_back({std::abs(u - f.u0), std::abs(u - f.u1), std::abs(v - f.v0), std::abs(v - f.v1),
                           std::abs(p.z() - top)});
      nearest.push_back(*std::min_element(distances.back().begin(), distances.back().end()));
    }
    // The window: twice the scatter, as the median of |N(0, sd)| (0.6745 sd) would give it.
    // A point's nearest of two faces is nearer than either, so that scatter is too small; the
    // window is wide enough that it cuts only strays. A floor for points exactly on the faces.
    const double sd =
        std::max(2.0 * quantile(nearest, 0.5) / 0.6745, 1e-4 * std::hypot(f.u1 - f.u0, f.v1 - f.v0));
    struct Sums {
      double w = 0, c = 0;           // the offset: weight, weighted coordinate
      double a = 0, aa = 0, ac = 0;  // a side's slope: along, along^2, along x across
    };
    std::array<Sums, 5> sums;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double u = uv[i].x(), v = uv[i].y(), z = points[i].z();
      for (std::size_t face = 0; face < 5; ++face) {
        const double d = distances[i][face] / sd;
        if (d > 3.0) continue;
        const double w = std::exp(-0.5 * d * d);
        const double across = face < 2 ? u : face < 4 ? v : z, along = face < 2 ? v : u;
        Sums& sum = sums[face];
        sum.w += w;
        sum.c += w * across;
        sum.a += w * along;
        sum.aa += w * along * along;
        sum.ac += w * along * across;
      }
    }
    const Footprint before = f;
    const auto faceAt = [&](std::size_t face, double now) {
      return sums[face].w > 0.0 ? sums[face].c / sums[face].w : now;
    };
    // A turn by a small angle d tilts a u side by du/dv = -d and a v side by dv/du = d; the
    // sides' regressions are pooled, each by how much of its length it spans.
    double tilt = 0.0, spread = 0.0;
    for (std::size_t side = 0; side < 4; ++side) {
      const Sums& sum = sums[side];
      if (sum.w <= 0.0) continue;
      const double sxx = sum.aa - sum.a * sum.a / sum.w, sxy = sum.ac - sum.a * sum.c / sum.w;
      tilt += side < 2 ? -sxy : sxy;
      spread += sxx;
    }
    f.u0 = faceAt(0, f.u0);
    f.u1 = faceAt(1, f.u1);
    f.v0 = faceAt(2, f.v0);
    f.v1 = faceAt(3, f.v1);
    top = faceAt(4, top);
    if (spread > 0.0) {
      // The same rectangle, its frame turned: the sides' offsets follow the centre.
      const Eigen::Vector2d centre = 0.5 * (f.u0 + f.u1) * f.u() + 0.5 * (f.v0 + f.v1) * f.v();
      const double half_u = 0.5 * (f.u1 - f.u0), half_v = 0.5 * (f.v1 - f.v0);
      f.yaw += std::atan(tilt / spread);
      f.u0 = centre.dot(f.u()) - half_u;
      f.u1 = centre.dot(f.u()) + half_u;
      f.v0 = centre.dot(f.v()) - half_v;
      f.v1 = centre.dot(f.v()) + half_v;
    }
    const double moved = std::abs(f.u0 - before.u0) + std::abs(f.u1 - before.u1) +
                         std::abs(f.v0 - before.v0) + std::abs(f.v1 - before.v1);
    if (std::abs(f.yaw - before.yaw) < 1e-7 && moved < 1e-9) break;
  }
  // Points on a box's faces hold the faces within millimetres of the trimmed rectangle. Points
  // that are not (a banana) draw them together into their middle; the box is then the trimmed
  // rectangle around them.
  const auto shrunk = [](double now, double start) { return now < 0.8 * start; };
  if (shrunk(f.u1 - f.u0, around.u1 - around.u0) || shrunk(f.v1 - f.v0, around.v1 - around.v0) ||
      shrunk(top, top_around)) {
    f = around;
    top = top_around;
  }
  const Eigen::Vector2d centre = 0.5 * (f.u0 + f.u1) * f.u() + 0.5 * (f.v0 + f.v1) * f.v();
  box.centre = Vector3(centre.x(), centre.y(), 0.0);
  const bool u_longer = (f.u1 - f.u0) >= (f.v1 - f.v0);
  box.yaw_rad = u_longer ? f.yaw : f.yaw + std::numbers::pi / 2.0;
  // The box stands on the table: its base is z = 0.
  box.edges_m = Vector3(std::max(f.u1 - f.u0, f.v1 - f.v0), std::min(f.u1 - f.u0, f.v1 - f.v0), top);
  box.valid = true;
  return box;
}

}  // namespace hx::shape
