// SPDX-License-Identifier: MIT
/// @file Lines drawn unlit in one colour: object edges, contours, camera pyramids, fitted boxes.
///
/// Unlit, because a line has no normal: lit, it turns black or grey with the view.
#pragma once

#include <Eigen/Core>
#include <Inventor/nodes/SoSeparator.h>

#include <vector>

#include "core/transform.h"
#include "inventor/node_ref.h"

namespace hx::inventor {

/// A polyline: two points or more, world frame (metres).
using Polyline = std::vector<Vector3>;

/// A separator whose shapes are drawn unlit in `colour` (RGB 0..1), lines `width_px` wide.
/// Add the shapes after the returned node's three children (light model, colour, style).
NodeRef<SoSeparator> makeUnlitGroup(const Eigen::Vector3f& colour, float width_px = 1.0f);

/// `polylines` as one coordinate list and one line set, added to `group`.
void addPolylines(SoSeparator& group, const std::vector<Polyline>& polylines);

}  // namespace hx::inventor
