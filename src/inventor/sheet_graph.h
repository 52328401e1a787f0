// SPDX-License-Identifier: MIT
/// @file The calibration sheet in the 3D view, as printed, lying where the session's world has
/// it, and the dot to touch next marked as where to touch next is (GuidanceGraph's marker).
#pragma once

#include <Inventor/nodes/SoSeparator.h>

#include <optional>

#include "core/transform.h"
#include "inventor/guidance_graph.h"
#include "inventor/node_ref.h"
#include "vision/calibration_sheet.h"

namespace hx::inventor {

class SheetGraph {
 public:
  /// The page of `sheet` at `T_world_sheet`, a hair above the table so that it is not lost in it.
  SheetGraph(const vision::CalibrationSheet& sheet, const Transform3& T_world_sheet);

  SoSeparator* root() const { return root_.get(); }
  /// Marks dot `number` (from 1) as the next to touch; none: no dot (a free touch, or done).
  void showNextDot(std::optional<int> number);
  std::optional<int> nextDot() const { return next_dot_; }

 private:
  NodeRef<SoSeparator> root_;
  vision::CalibrationSheet sheet_;
  Transform3 T_world_sheet_;
  GuidanceGraph marker_;
  std::optional<int> next_dot_;
};

}  // namespace hx::inventor
