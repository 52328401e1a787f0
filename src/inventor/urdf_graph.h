// SPDX-License-Identifier: MIT
/// @file A URDF hand as an Open Inventor graph, for display: the same tree of named
/// SoSeparator/SoTransform frames as the human hand's graph (hand_graph.h), so HandPoser
/// poses it, with each link's visual geometry below its frame.
#pragma once

#include <Inventor/nodes/SoSeparator.h>

#include <string>
#include <vector>

#include "hand/urdf_hand.h"
#include "inventor/node_ref.h"

namespace hx::inventor {

struct UrdfHandGraph {
  NodeRef<SoSeparator> graph;
  /// One sentence per mesh that could not be drawn (missing, or unreadable), which is drawn
  /// as its link's bounding box instead.
  std::vector<std::string> warnings;
};

/// The graph of `hand` in its zero configuration. Boxes, cylinders and spheres are Coin's
/// shapes; meshes are read by Coin (`.iv`, `.wrl`) or by assimp (STL, COLLADA, OBJ ...), scaled
/// as the URDF says. A link without visuals shows nothing; every fingertip gets its mark.
UrdfHandGraph makeUrdfHandGraph(const hand::UrdfHand& hand);

}  // namespace hx::inventor
