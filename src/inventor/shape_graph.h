// SPDX-License-Identifier: MIT
/// @file Fitted shapes as an Inventor graph, for display: each part a translucent surface of
/// its own colour, over the points, so that the points inside stay visible.
#pragma once

#include <Eigen/Core>
#include <Inventor/nodes/SoSeparator.h>

#include <vector>

#include "core/triangle_mesh.h"
#include "inventor/node_ref.h"

class SoSwitch;

namespace hx::inventor {

/// A mesh (world frame) as a lit, two-sided surface in `colour`; `transparency` 0 is opaque.
NodeRef<SoSeparator> makeSurface(const TriangleMesh& mesh_world, const Eigen::Vector3f& colour,
                                 float transparency);

/// The colour of a fitted shape's part `index`, the same in the 3D view and in lists.
Eigen::Vector3f partColour(std::size_t index);

class ShapeGraph {
 public:
  ShapeGraph();

  SoSeparator* root() const { return root_.get(); }
  /// Shows these parts (one mesh each, world frame) in place of those shown; none clears.
  void show(const std::vector<TriangleMesh>& parts_world);
  std::size_t partCount() const;
  /// Hides the shape, or shows it again, without losing it.
  void setVisible(bool visible);
  bool shown() const;

 private:
  NodeRef<SoSeparator> root_;
  SoSwitch* switch_ = nullptr;  // the nodes belong to root_
  SoSeparator* parts_ = nullptr;
};

}  // namespace hx::inventor
