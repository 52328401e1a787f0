// SPDX-License-Identifier: MIT
/// @file How a session's touched surface came to be known, touch by touch: its mesh (the
/// Gaussian-process mean's zero level where a contact is near) against the true surface, after
/// each touch, until it is within 5 mm (Chamfer) and its F-score at 5 mm reaches 0.9; and at
/// the end. The true surface's part that stands on the table is left out: no finger touches it.
#pragma once

#include <optional>
#include <vector>

#include "core/triangle_mesh.h"
#include "explore/exploration_session.h"
#include "explore/touched_surface.h"

namespace hx::explore {

struct SurfaceProgress {
  long long touches = 0;
  /// The first touch after which the surface was within 5 mm (Chamfer) of the truth; none when
  /// it never was.
  std::optional<long long> touches_to_chamfer_5mm;
  /// The first touch after which its F-score at 5 mm was 0.9 or more.
  std::optional<long long> touches_to_f90_5mm;
  /// Of the surface at the end; none without a surface (no contact).
  std::optional<double> chamfer_m;
  double f_score_5mm = 0.0;
  /// After each touch measured: its number, the Chamfer distance and the F-score.
  struct Step {
    long long touch = 0;
    double chamfer_m = 0.0, f_score_5mm = 0.0;
  };
  std::vector<Step> steps;
};

/// The touched surface's mesh: the zero level of `surface`'s mean over the contacts' box and
/// `margin_m` round it, on a grid of `spacing_m`.
TriangleMesh touchedSurfaceMesh(const surface::GpSurface& surface, const std::vector<Vector3>& contacts,
                                double spacing_m = 0.004, double margin_m = 0.02);

/// The session's surface against `truth`, after every touch until both thresholds are met, then
/// at the end.
SurfaceProgress surfaceProgress(const ExplorationSession& session, const TriangleMesh& truth,
                                const TouchedSurfaceOptions& options = {});

}  // namespace hx::explore
