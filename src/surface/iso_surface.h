// SPDX-License-Identifier: MIT
/// @file A surface where a function sampled on a regular grid crosses a level, as a triangle
/// mesh. Each grid cube is cut into six tetrahedra around its main diagonal and each
/// tetrahedron is cut where the values change sign ("marching tetrahedra"): no case table,
/// no ambiguous cube, and a mesh without holes wherever the values are known.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "core/transform.h"
#include "core/triangle_mesh.h"

namespace hx::surface {

/// Values of a function at the corners of a regular grid: point (i, j, k) is at
/// origin + spacing * (i, j, k); i runs fastest in `values`. NaN means unknown.
struct ScalarGrid {
  Vector3 origin = Vector3::Zero();
  double spacing = 0.0;
  std::array<int, 3> size{0, 0, 0};
  std::vector<double> values;

  /// A grid of `size` corners over [low, low + spacing * (size - 1)], every value NaN.
  static ScalarGrid over(const Vector3& low, double spacing, const std::array<int, 3>& size);
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(size[0]) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(size[1]) * k);
  }
  Vector3 point(int i, int j, int k) const { return origin + spacing * Vector3(i, j, k); }
};

/// Where `grid` crosses `level`: vertices on the grid's edges (linear between the corners),
/// shared between the triangles that meet there; triangles counter-clockwise seen from the
/// side whose values are above `level`. Cubes with an unknown corner are left out.
/// @throws std::invalid_argument for a grid whose values do not match its size.
TriangleMesh isoSurface(const ScalarGrid& grid, double level = 0.0);

}  // namespace hx::surface
