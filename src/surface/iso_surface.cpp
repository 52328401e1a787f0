// SPDX-License-Identifier: MIT
#include "surface/iso_surface.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace hx::surface {
namespace {

// A cube's corners by their offsets (bit 0: +i, bit 1: +j, bit 2: +k), and its six
// tetrahedra around the diagonal from corner 0 to corner 7: each walks from 0 to 7 along
// the cube's edges by a different order of the three directions.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra{
    {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}}};

}  // namespace

ScalarGrid ScalarGrid::over(const Vector3& low, double spacing, const std::array<int, 3>& size) {
  ScalarGrid grid;
  grid.origin = low;
  grid.spacing = spacing;
  grid.size = size;
  grid.values.assign(static_cast<std::size_t>(size[0]) * size[1] * size[2],
                     std::numeric_limits<double>::quiet_NaN());
  return grid;
}

TriangleMesh isoSurface(const ScalarGrid& grid, double level) {
  const std::size_t corners = static_cast<std::size_t>(std::max(grid.size[0], 0)) *
                              std::max(grid.size[1], 0) * std::max(grid.size[2], 0);
  if (grid.values.size() != corners) {
    throw std::invalid_argument("iso-surface: a grid of " + std::to_string(grid.size[0]) + " x " +
                                std::to_string(grid.size[1]) + " x " + std::to_string(grid.size[2]) +
                                " corners holds " + std::to_string(grid.values.size()) + " values");
  }
  TriangleMesh mesh;
  // One vertex per crossed grid edge, named by its two corners' indices.
  std::unordered_map<std::uint64_t, std::uint32_t> vertex_of_edge;
  const auto vertexOn = [&](std::size_t a, const Vector3& pa, double va, std::size_t b, const Vector3& pb,
                            double vb) {
    const std::uint64_t key =
        a < b ? (static_cast<std::uint64_t>(a) << 32) | b : (static_cast<std::uint64_t>(b) << 32) | a;
    const auto [it, added] =
        vertex_of_edge.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
    if (added) {
      const double t = (level - va) / (vb - va);
      mesh.vertices.push_back(pa + t * (pb - pa));
    }
    return it->second;
  };
  // A triangle faces the side above the level: from a corner below towards one above.
  const auto addTriangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, const Vector3& upwards) {
    const Vector3 normal = (mesh.vertices[b] - mesh.vertices[a]).cross(mesh.vertices[c] - mesh.vertices[a]);
    if (normal.dot(upwards) >= 0.0)
      mesh.triangles.push_back({a, b, c});
    else
      mesh.triangles.push_back({a, c, b});
  };

  std::array<std::size_t, 8> index{};
  std::array<Vector3, 8> point;
  std::array<double, 8> value{};
  for (int k = 0; k + 1 < grid.size[2]; ++k) {
    for (int j = 0; j + 1 < grid.size[1]; ++j) {
      for (int i = 0; i + 1 < grid.size[0]; ++i) {
        bool known = true, above = false, below = false;
        for (int c = 0; c < 8; ++c) {
          const int ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + ((c >> 2) & 1);
          index[c] = grid.index(ci, cj, ck);
          value[c] = grid.values[index[c]];
          known = known && std::isfinite(value[c]);
          (value[c] > level ? above : below) = true;
        }
        if (!known || !above || !below) continue;
        for (int c = 0; c < 8; ++c)
          point[c] = grid.point(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        for (const auto& tetrahedron : kTetrahedra) {
          std::array<int, 4> up{}, down{};
          int ups = 0, downs = 0;
          for (int c : tetrahedron) (value[c] > level ? up[ups++] : down[downs++]) = c;
          if (ups == 0 || downs == 0) continue;
          const auto cut = [&](int a, int b) {
            return vertexOn(index[a], point[a], value[a], index[b], point[b], value[b]);
          };
          Vector3 upwards = Vector3::Zero();
          for (int u = 0; u < ups; ++u) upwards += point[up[u]] / ups;
          for (int d = 0; d < downs; ++d) upwards -= point[down[d]] / downs;
          if (ups == 1 || downs == 1) {
            // One corner apart from the other three: one triangle round it.
            const bool lone_up = ups == 1;
            const int lone = lone_up ? up[0] : down[0];
            const std::array<int, 4>& others = lone_up ? down : up;
            addTriangle(cut(lone, others[0]), cut(lone, others[1]), cut(lone, others[2]), upwards);
          } else {
            // Two and two: a quadrilateral, its corners in order round the tetrahedron.
            const std::uint32_t a = cut(up[0], down[0]), b = cut(up[0], down[1]), c = cut(up[1], down[1]),
                                d = cut(up[1], down[0]);
            addTriangle(a, b, c, upwards);
            addTriangle(a, c, d, upwards);
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace hx::surface
