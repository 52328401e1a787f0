// SPDX-License-Identifier: MIT
/// @file Each point's uncertainty drawn as the ellipsoid its covariance gives it: the region
/// that holds the true point with 95 % probability, all the ellipsoids in one face set.
#pragma once

#include <Inventor/nodes/SoSeparator.h>

#include <vector>

#include "core/transform.h"
#include "core/triangle_mesh.h"
#include "inventor/node_ref.h"

class SoSwitch;

namespace hx::inventor {

/// The 95 % ellipsoids of `covariances` (m^2) around `centres_world`, one closed mesh each.
/// @throws std::invalid_argument when the two counts differ.
TriangleMesh ellipsoidMeshes(const std::vector<Vector3>& centres_world,
                             const std::vector<Matrix3>& covariances);

class EllipsoidGraph {
 public:
  EllipsoidGraph();

  SoSeparator* root() const { return root_.get(); }
  /// Replaces the ellipsoids shown.
  void show(const std::vector<Vector3>& centres_world, const std::vector<Matrix3>& covariances);
  std::size_t size() const { return size_; }
  void setVisible(bool visible);
  bool visible() const { return visible_; }

 private:
  NodeRef<SoSeparator> root_;
  SoSwitch* switch_ = nullptr;  // belongs to root_
  std::size_t size_ = 0;
  bool visible_ = false;
};

}  // namespace hx::inventor
