// SPDX-License-Identifier: MIT
/// @file Every fitted shape behind one interface: its kind, its primitives (each a size, two
/// exponents and a pose, as a superquadric is written), a residual and an inlier flag per
/// point, the RMS and a quality figure. The plane, the upright box, one superquadric and a
/// decomposition into several are fits of this kind.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/transform.h"
#include "core/triangle_mesh.h"
#include "shape/plane_and_box.h"
#include "shape/superquadric.h"
#include "shape/superquadric_fit.h"

namespace hx::shape {

enum class ShapeKind { kPlane, kBox, kSuperquadric, kSuperquadrics };

/// "plane", "box", "superquadric", "superquadrics": the names of files and command lines.
std::string_view shapeKindName(ShapeKind kind);
std::optional<ShapeKind> parseShapeKind(std::string_view name);

/// One piece of a fitted shape, written as a superquadric: the semi-axes, the exponents and
/// the pose of its own frame in the cloud's (p = R p_local + t). A box is the limit of
/// exponents 0; a plane is a flat box of thickness 0 whose z is the plane's normal.
struct Primitive {
  enum class Kind { kPlane, kBox, kSuperquadric };
  Kind kind = Kind::kSuperquadric;
  Vector3 size_m = Vector3::Zero();
  Eigen::Vector2d epsilon = Eigen::Vector2d::Zero();
  Transform3 T_cloud_primitive = Transform3::Identity();
  /// A hollow taken out of the shape's other primitives (a mug's inside), not a solid part.
  bool cavity = false;

  static Primitive of(const Superquadric& sq);
  /// An upright box standing on the table (z = 0) of the cloud's frame.
  static Primitive of(const BoxFit& box);
  /// The superquadric it is; for a box, the squarest one the fit allows (e = 0.1).
  Superquadric superquadric() const;
  /// Its surface as triangles in the cloud's frame (a plane: its rectangle).
  TriangleMesh surface() const;
  /// The distance from a point to its surface (radial for a superquadric, exact for the rest).
  double distance(const Vector3& p_cloud) const;
  /// Whether a point is strictly inside (a plane has no inside).
  bool contains(const Vector3& p_cloud) const;
};

struct ShapeFit {
  ShapeKind kind = ShapeKind::kSuperquadric;
  std::vector<Primitive> primitives;
  std::vector<double> residuals_m;  ///< per point, its distance to the nearest primitive
  std::vector<bool> inliers;        ///< per point
  std::vector<int> parts;           ///< per point, the index of its primitive; -1 for an outlier
  double rms_m = 0.0;               ///< of the inliers' residuals
  /// The share of points the fit explains (inliers over points), from 0 to 1.
  double quality = 0.0;

  std::size_t inlierCount() const;
  /// Sets `inliers`, `rms_m` and `quality` from `residuals_m`: a point is an outlier where
  /// `inlier` says so or, without it, beyond three robust standard deviations of the
  /// residuals. Outliers get part -1.
  void summarize(const std::vector<bool>* inlier = nullptr);
  /// Primitive k's part of the shape's surface, as triangles: where it is outside the other
  /// solids and the cavities, or for a cavity, inside a solid (its faces turned to look in).
  TriangleMesh surfaceOf(std::size_t k) const;
  /// The shape's surface in one mesh: every primitive's part of it.
  TriangleMesh surface() const;
  /// About `count` points spread uniformly over the shape's surface: where parts overlap, the
  /// surface of one inside another is left out, and so is a solid's surface inside a cavity;
  /// a cavity's surface counts where it runs inside a solid. What the shape's distances to
  /// the truth (Chamfer, F-score) are measured on.
  std::vector<Vector3> outerSurfaceSamples(std::size_t count, std::uint64_t seed = 1) const;
};

struct ShapeFitOptions {
  double outlier_ratio = 0.2;  ///< prior share of outliers for the superquadric fits
  /// The previous fit of the same kind, so that a refit after a few more points stays near it.
  std::optional<ShapeFit> previous;
  /// For the superquadric fits: the side of a plane the shape stays on, as an object stands on
  /// a table (a session's world has the table top at z = 0).
  std::optional<HalfSpace> support;
};

/// Fits a shape of `kind` to the points (any frame, any unit).
/// @throws std::invalid_argument for points the kind cannot take (too few, a NaN, coplanar
///   points for a superquadric), with what to do instead.
ShapeFit fitShape(const std::vector<Vector3>& points, ShapeKind kind, const ShapeFitOptions& options = {});

}  // namespace hx::shape
