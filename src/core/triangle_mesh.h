// SPDX-License-Identifier: MIT
/// @file A triangle mesh as the shape fits and the object models give it: vertices in metres
/// and triangles as three vertex indices each, counter-clockwise seen from outside.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/transform.h"

namespace hx {

struct TriangleMesh {
  std::vector<Vector3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  /// Appends another mesh, its indices shifted past this one's vertices.
  void append(const TriangleMesh& other) {
    const auto offset = static_cast<std::uint32_t>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (const auto& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  /// The corners of the axis-aligned box around the vertices (low, high); zeros when empty.
  std::array<Vector3, 2> bounds() const {
    if (vertices.empty()) return {Vector3::Zero(), Vector3::Zero()};
    Vector3 low = vertices.front(), high = low;
    for (const Vector3& v : vertices) {
      low = low.cwiseMin(v);
      high = high.cwiseMax(v);
    }
    return {low, high};
  }
  double area() const {
    double sum = 0.0;
    for (const auto& t : triangles) {
      sum += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
    }
    return sum;
  }
};

}  // namespace hx
