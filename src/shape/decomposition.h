// SPDX-License-Identifier: MIT
/// @file An object taken apart into superquadrics (a mug's body and handle): a hierarchy of
/// splits, each the best of three cuts of one part's points (two clusters; the points its
/// superquadric explains against those it does not; its core against what sticks out of it),
/// kept while it makes the whole fit markedly closer, up to a number of parts. The search runs
/// on a sample of the points and is judged on all of them. Points that lie a wall's thickness
/// inside the solids (a mug's inner wall) become a cavity, one more superquadric taken out of
/// them (docs/shapes.md).
#pragma once

#include <optional>
#include <vector>

#include "core/transform.h"
#include "shape/shape_fit.h"
#include "shape/superquadric_fit.h"

namespace hx::shape {

struct DecompositionOptions {
  double outlier_ratio = 0.2;
  int max_parts = 5;
  /// A split is kept when it lowers the clipped two-way distance between the parts and the
  /// points by at least this share.
  double min_gain = 0.15;
  /// The parts of the previous decomposition of nearly the same points (a session's refit
  /// after a few more contacts): they are carried over (each point to its nearest, each part
  /// refitted from where it was), and a fresh decomposition replaces them only when it is
  /// closer by `min_gain`, so that successive fits do not jump.
  std::vector<Superquadric> previous;
  /// Whether the previous decomposition had a cavity. Its solids were then fitted without the
  /// cavity's lining and are carried over to a hollow found again; solids fitted to the lining
  /// as well (before it was found) sit between the walls and are not.
  bool previous_hollow = false;
  /// The side of a plane every part stays on (the table).
  std::optional<HalfSpace> support;
};

/// The decomposition as a fit of kind kSuperquadrics: one primitive a part, the cavity (if
/// any) last with `cavity` set, each point's part in `parts` (-1 for a point no part
/// explains, counted as an outlier).
/// @throws std::invalid_argument as fitSuperquadric() does for the whole cloud.
ShapeFit decompose(const std::vector<Vector3>& points, const DecompositionOptions& options = {});

}  // namespace hx::shape
