// SPDX-License-Identifier: MIT
#include "shape/shape_fit.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "shape/decomposition.h"
#include "shape/plane_and_box.h"
#include "shape/superquadric_fit.h"
#include "shape/surface_metrics.h"

namespace hx::shape {
namespace {

/// The median absolute residual scaled to a Gaussian's standard deviation.
double robustSpread(std::vector<double> residuals) {
  if (residuals.empty()) return 0.0;
  for (double& r : residuals) r = std::abs(r);
  std::nth_element(residuals.begin(), residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2),
                   residuals.end());
  return 1.4826 * residuals[residuals.size() / 2];
}

ShapeFit planeFit(const std::vector<Vector3>& points) {
  const PlaneFit plane = fitPlane(points);
  if (!plane.valid) throwInvalidArgument("hx::shape::fitShape()", "no plane: " + plane.reason);
  // The rectangle of the points in the plane, along their principal direction in it.
  Matrix3 scatter = Matrix3::Zero();
  for (const Vector3& p : points) scatter += (p - plane.centroid) * (p - plane.centroid).transpose();
  const Vector3 along = Eigen::SelfAdjointEigenSolver<Matrix3>(scatter).eigenvectors().col(2);
  Matrix3 R;
  R.col(2) = plane.normal;
  R.col(0) = (along - along.dot(plane.normal) * plane.normal).normalized();
  R.col(1) = R.col(2).cross(R.col(0));
  Eigen::Vector2d low = Eigen::Vector2d::Constant(1e300), high = Eigen::Vector2d::Constant(-1e300);
  for (const Vector3& p : points) {
    const Eigen::Vector2d in_plane = (R.transpose() * (p - plane.centroid)).head<2>();
    low = low.cwiseMin(in_plane);
    high = high.cwiseMax(in_plane);
  }
  Primitive primitive;
  primitive.kind = Primitive::Kind::kPlane;
  primitive.size_m = Vector3(0.5 * (high.x() - low.x()), 0.5 * (high.y() - low.y()), 0.0);
  primitive.T_cloud_primitive.linear() = R;
  primitive.T_cloud_primitive.translation() = plane.centroid + R.leftCols<2>() * (0.5 * (low + high));
  ShapeFit fit;
  fit.kind = ShapeKind::kPlane;
  fit.primitives.push_back(primitive);
  for (double d : plane.signed_distances_m) fit.residuals_m.push_back(std::abs(d));
  fit.summarize();
  return fit;
}

ShapeFit boxFit(const std::vector<Vector3>& points) {
  for (const Vector3& p : points) {
    if (!p.allFinite())
      throwInvalidArgument("hx::shape::fitShape()", "a point has a coordinate that is not a finite number");
  }
  const BoxFit box = fitUprightBox(points);
  if (!box.valid) {
    throwInvalidArgument("hx::shape::fitShape()", "an upright box needs at least 8 points, the cloud has " +
                                                      std::to_string(points.size()));
  }
  const Primitive primitive = Primitive::of(box);
  ShapeFit fit;
  fit.kind = ShapeKind::kBox;
  fit.primitives.push_back(primitive);
  for (const Vector3& p : points) fit.residuals_m.push_back(primitive.distance(p));
  fit.summarize();
  return fit;
}

ShapeFit superquadricFit(const std::vector<Vector3>& points, const ShapeFitOptions& options) {
  SuperquadricFitOptions sq_options;
  sq_options.outlier_ratio = options.outlier_ratio;
  sq_options.support = options.support;
  if (options.previous && options.previous->kind == ShapeKind::kSuperquadric &&
      !options.previous->primitives.empty()) {
    sq_options.start = options.previous->primitives.front().superquadric();
  }
  const SuperquadricFit sq = fitSuperquadric(points, sq_options);
  ShapeFit fit;
  fit.kind = ShapeKind::kSuperquadric;
  fit.primitives.push_back(Primitive::of(sq.shape));
  std::vector<bool> inlier;
  for (std::size_t i = 0; i < points.size(); ++i) {
    fit.residuals_m.push_back(std::abs(sq.distances_m[i]));
    inlier.push_back(sq.inlier_probability[i] > 0.5);
  }
  fit.summarize(&inlier);
  return fit;
}

/// The distance from a point in a box's frame to its surface, inside or out.
double distanceToBox(const Vector3& local, const Vector3& half) {
  const Vector3 beyond = local.cwiseAbs() - half;
  if ((beyond.array() > 0.0).any()) return beyond.cwiseMax(0.0).norm();
  return -beyond.maxCoeff();
}

/// Whether a point of primitive `own`'s surface is on the shape's: a solid's outside the other
/// solids and every cavity, a cavity's inside a solid and outside the other cavities.
bool onShapesSurface(const std::vector<Primitive>& primitives, std::size_t own, const Vector3& p) {
  bool in_solid = false, in_cavity = false;
  for (std::size_t k = 0; k < primitives.size(); ++k) {
    if (k == own || !primitives[k].contains(p)) continue;
    (primitives[k].cavity ? in_cavity : in_solid) = true;
  }
  return primitives[own].cavity ? in_solid && !in_cavity : !in_solid && !in_cavity;
}

}  // namespace

std::string_view shapeKindName(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kPlane:
      return "plane";
    case ShapeKind::kBox:
      return "box";
    case ShapeKind::kSuperquadric:
      return "superquadric";
    case ShapeKind::kSuperquadrics:
      return "superquadrics";
  }
  return "superquadric";
}

std::optional<ShapeKind> parseShapeKind(std::string_view name) {
  for (ShapeKind kind :
       {ShapeKind::kPlane, ShapeKind::kBox, ShapeKind::kSuperquadric, ShapeKind::kSuperquadrics}) {
    if (shapeKindName(kind) == name) return kind;
  }
  return std::nullopt;
}

Primitive Primitive::of(const Superquadric& sq) {
  return Primitive{Kind::kSuperquadric, sq.size_m, sq.epsilon, sq.T_cloud_sq};
}

Primitive Primitive::of(const BoxFit& box) {
  Primitive primitive;
  primitive.kind = Kind::kBox;
  primitive.size_m = 0.5 * box.edges_m;
  primitive.T_cloud_primitive.linear() = Eigen::AngleAxisd(box.yaw_rad, Vector3::UnitZ()).toRotationMatrix();
  primitive.T_cloud_primitive.translation() = box.centre + Vector3(0.0, 0.0, 0.5 * box.edges_m.z());
  return primitive;
}

Superquadric Primitive::superquadric() const {
  Superquadric sq;
  sq.size_m = size_m.cwiseMax(1e-9);
  sq.epsilon = kind == Kind::kSuperquadric ? epsilon : Eigen::Vector2d::Constant(kMinEpsilon);
  sq.T_cloud_sq = T_cloud_primitive;
  return sq;
}

TriangleMesh Primitive::surface() const {
  if (kind == Kind::kSuperquadric) return surfaceMesh(superquadric());
  TriangleMesh mesh;
  const Vector3& h = size_m;
  if (kind == Kind::kPlane) {
    for (const auto& [u, v] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
      mesh.vertices.push_back(T_cloud_primitive * Vector3(u * h.x(), v * h.y(), 0.0));
    }
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    return mesh;
  }
  for (int corner = 0; corner < 8; ++corner) {
    mesh.vertices.push_back(T_cloud_primitive * Vector3((corner & 1) ? h.x() : -h.x(),
                                                        (corner & 2) ? h.y() : -h.y(),
                                                        (corner & 4) ? h.z() : -h.z()));
  }
  // Two triangles a face, counter-clockwise seen from outside.
  mesh.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                    {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return mesh;
}

double Primitive::distance(const Vector3& p_cloud) const {
  const Vector3 local = T_cloud_primitive.inverse() * p_cloud;
  switch (kind) {
    case Kind::kPlane:
      return std::abs(local.z());
    case Kind::kBox:
      return distanceToBox(local, size_m);
    case Kind::kSuperquadric:
      return std::abs(radialDistance(superquadric(), p_cloud));
  }
  return std::numeric_limits<double>::infinity();
}

bool Primitive::contains(const Vector3& p_cloud) const {
  switch (kind) {
    case Kind::kPlane:
      return false;
    case Kind::kBox:
      return ((T_cloud_primitive.inverse() * p_cloud).cwiseAbs() - size_m).maxCoeff() < 0.0;
    case Kind::kSuperquadric:
      return insideOutside(superquadric(), p_cloud) < 1.0;
  }
  return false;
}

std::vector<Vector3> ShapeFit::outerSurfaceSamples(std::size_t count, std::uint64_t seed) const {
  const TriangleMesh whole = surface();
  std::vector<Vector3> samples;
  for (const Vector3& facet_point : sampleSurface(whole, count, seed)) {
    // Which primitive the point is on: the one nearest (its own, up to the facets' sag).
    std::size_t own = 0;
    for (std::size_t k = 1; k < primitives.size(); ++k) {
      if (primitives[k].distance(facet_point) < primitives[own].distance(facet_point)) own = k;
    }
    const Vector3 p = primitives[own].kind == Primitive::Kind::kSuperquadric
                          ? projectRadially(primitives[own].superquadric(), facet_point)
                          : facet_point;
    if (onShapesSurface(primitives, own, p)) samples.push_back(p);
  }
  return samples;
}

std::size_t ShapeFit::inlierCount() const {
  return static_cast<std::size_t>(std::count(inliers.begin(), inliers.end(), true));
}

void ShapeFit::summarize(const std::vector<bool>* inlier) {
  const double spread = robustSpread(residuals_m);
  double sum_squares = 0.0;
  std::size_t inlier_count = 0;
  inliers.assign(residuals_m.size(), false);
  if (parts.empty()) parts.assign(residuals_m.size(), 0);
  for (std::size_t i = 0; i < residuals_m.size(); ++i) {
    const bool in = inlier ? (*inlier)[i] : std::abs(residuals_m[i]) <= std::max(3.0 * spread, 1e-12);
    inliers[i] = in;
    if (!in) {
      parts[i] = -1;
      continue;
    }
    ++inlier_count;
    sum_squares += residuals_m[i] * residuals_m[i];
  }
  rms_m = inlier_count > 0 ? std::sqrt(sum_squares / static_cast<double>(inlier_count)) : 0.0;
  quality =
      residuals_m.empty() ? 0.0 : static_cast<double>(inlier_count) / static_cast<double>(residuals_m.size());
}

TriangleMesh ShapeFit::surfaceOf(std::size_t k) const {
  const TriangleMesh whole = primitives[k].surface();
  TriangleMesh shown;
  // Only the vertices of the triangles kept, renumbered in the order they are first used.
  std::vector<std::uint32_t> renumbered(whole.vertices.size(), std::numeric_limits<std::uint32_t>::max());
  const auto vertex = [&](std::uint32_t v) {
    if (renumbered[v] == std::numeric_limits<std::uint32_t>::max()) {
      renumbered[v] = static_cast<std::uint32_t>(shown.vertices.size());
      shown.vertices.push_back(whole.vertices[v]);
    }
    return renumbered[v];
  };
  for (const auto& t : whole.triangles) {
    const Vector3 centre = (whole.vertices[t[0]] + whole.vertices[t[1]] + whole.vertices[t[2]]) / 3.0;
    if (!onShapesSurface(primitives, k, centre)) continue;
    // A cavity's faces look into it, from the solid around.
    const std::array corners = primitives[k].cavity ? std::array{t[0], t[2], t[1]} : t;
    shown.triangles.push_back({vertex(corners[0]), vertex(corners[1]), vertex(corners[2])});
  }
  return shown;
}

TriangleMesh ShapeFit::surface() const {
  TriangleMesh mesh;
  for (std::size_t k = 0; k < primitives.size(); ++k) mesh.append(surfaceOf(k));
  return mesh;
}

ShapeFit fitShape(const std::vector<Vector3>& points, ShapeKind kind, const ShapeFitOptions& options) {
  switch (kind) {
    case ShapeKind::kPlane:
      return planeFit(points);
    case ShapeKind::kBox:
      return boxFit(points);
    case ShapeKind::kSuperquadric:
      return superquadricFit(points, options);
    case ShapeKind::kSuperquadrics: {
      DecompositionOptions decomposition;
      decomposition.outlier_ratio = options.outlier_ratio;
      decomposition.support = options.support;
      if (options.previous && options.previous->kind == ShapeKind::kSuperquadrics) {
        for (const Primitive& primitive : options.previous->primitives) {
          if (!primitive.cavity) decomposition.previous.push_back(primitive.superquadric());
          decomposition.previous_hollow = decomposition.previous_hollow || primitive.cavity;
        }
      }
      return decompose(points, decomposition);
    }
  }
  return superquadricFit(points, options);
}

}  // namespace hx::shape
