// SPDX-License-Identifier: MIT
/// @file Where to touch next, drawn: the touched surface coloured by how sure it is (green
/// where known within the tolerance, amber up to three times it, red beyond), and the guide's
/// marker with an arrow coming in against the surface's normal.
#pragma once

#include <Inventor/nodes/SoSeparator.h>

#include <optional>
#include <vector>

#include "core/transform.h"
#include "core/triangle_mesh.h"
#include "inventor/node_ref.h"

class SoSwitch;

namespace hx::inventor {

class GuidanceGraph {
 public:
  GuidanceGraph();

  SoSeparator* root() const { return root_.get(); }
  /// Replaces the surface shown; `vertex_sd_m` per vertex of `mesh_world`.
  void showSurface(const TriangleMesh& mesh_world, const std::vector<double>& vertex_sd_m,
                   double tolerance_m);
  /// The marker at p_world with its arrow along -normal_world; none hides them.
  void showMarker(const std::optional<Vector3>& p_world, const Vector3& normal_world = Vector3::UnitZ());
  void setVisible(bool visible);
  bool visible() const { return visible_; }
  /// For tests: the triangles shown as known and as not, and whether the marker is.
  std::size_t knownTriangles() const { return known_triangles_; }
  std::size_t unknownTriangles() const { return unknown_triangles_; }
  bool markerShown() const { return marker_shown_; }

 private:
  NodeRef<SoSeparator> root_;
  SoSwitch* switch_ = nullptr;  // the nodes belong to root_
  SoSeparator* surface_ = nullptr;
  SoSeparator* marker_ = nullptr;
  bool visible_ = true, marker_shown_ = false;
  std::size_t known_triangles_ = 0, unknown_triangles_ = 0;
};

}  // namespace hx::inventor
