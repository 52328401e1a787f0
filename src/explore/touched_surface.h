// SPDX-License-Identifier: MIT
/// @file What a session's contacts say of the touched surface, kept up to date as the session
/// grows: each contact goes into a Gaussian-process surface (surface/gp_surface.h) with the
/// sd its covariance gives it and the outward normal its fingertip's pad gives it, and the
/// fingertips' free space goes in too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "explore/exploration_session.h"
#include "surface/gp_surface.h"

namespace hx::explore {

struct TouchedSurfaceOptions {
  surface::GpSurfaceOptions process;
  /// Free space is taken no denser than this: near points say little more, and cost as much.
  double free_space_spacing_m = 0.01;
  /// A contact without a complete covariance gets this sd per axis.
  double fallback_sd_m = 0.003;
  /// A contact's normal is the least spread direction of the contacts within this radius,
  /// turned towards the hand (which is always outside the object), when there are enough.
  double normal_radius_m = 0.015;
  std::size_t normal_min_neighbours = 8;
};

class TouchedSurface {
 public:
  /// `model` is the session's own (ExplorationSession::model()); it must outlive this.
  explicit TouchedSurface(const hand::HandModel& model, const TouchedSurfaceOptions& options = {});

  /// Takes the session's contacts and free space after those taken before.
  void update(const ExplorationSession& session);
  /// The same, up to the first `contacts_end` contacts and `free_space_end` free-space points:
  /// the surface as it stood earlier in the session.
  void update(const ExplorationSession& session, std::size_t contacts_end, std::size_t free_space_end);
  const surface::GpSurface& surface() const { return surface_; }
  std::size_t contactsTaken() const { return contacts_taken_; }
  std::size_t freeSpaceTaken() const { return free_points_kept_; }

 private:
  const hand::HandModel& model_;
  TouchedSurfaceOptions options_;
  surface::GpSurface surface_;
  std::size_t contacts_taken_ = 0, free_space_seen_ = 0, free_points_kept_ = 0;
  std::vector<Vector3> free_kept_;
  std::vector<Vector3> contact_points_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> contacts_by_cell_;  // normal_radius_m cells
  std::optional<Vector3> normalFromNeighbours(const ContactPoint& contact) const;
  std::int64_t cellKey(const Vector3& p, int dx = 0, int dy = 0, int dz = 0) const;
};

}  // namespace hx::explore
