// SPDX-License-Identifier: MIT
#include "explore/touched_surface.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "hand/kinematics.h"

namespace hx::explore {

TouchedSurface::TouchedSurface(const hand::HandModel& model, const TouchedSurfaceOptions& options)
    : model_(model), options_(options), surface_(options.process) {}

std::int64_t TouchedSurface::cellKey(const Vector3& p, int dx, int dy, int dz) const {
  const auto index = [&](double v, int d) {
    return static_cast<std::int64_t>(std::floor(v / options_.normal_radius_m)) + d + (1 << 20);
  };
  return (index(p.x(), dx) << 42) | (index(p.y(), dy) << 21) | index(p.z(), dz);
}

std::optional<Vector3> TouchedSurface::normalFromNeighbours(const ContactPoint& contact) const {
  std::vector<Vector3> near;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto cell = contacts_by_cell_.find(cellKey(contact.p_world, dx, dy, dz));
        if (cell == contacts_by_cell_.end()) continue;
        for (std::size_t i : cell->second)
          if ((contact_points_[i] - contact.p_world).norm() < options_.normal_radius_m)
            near.push_back(contact_points_[i]);
      }
  // Where the cloud cannot say, the fingertip's end points into the surface.
  const hand::JointVector theta =
      contact.theta.unaryExpr([](double a) { return std::isfinite(a) ? a : 0.0; });
  const Vector3 end_wrist = hand::fingertipDirection(model_, theta, contact.finger);
  if (!end_wrist.allFinite()) return std::nullopt;
  const Vector3 into = contact.T_world_wrist.linear() * end_wrist;
  if (near.size() < options_.normal_min_neighbours) return Vector3(-into);
  Vector3 mean = Vector3::Zero();
  for (const Vector3& p : near) mean += p / static_cast<double>(near.size());
  Matrix3 scatter = Matrix3::Zero();
  for (const Vector3& p : near) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix3> eigen(scatter);
  // Points along a line (a stroke traced once) leave the normal free about the line: the
  // fingertip's end, square to the line, settles it.
  if (eigen.eigenvalues()[1] < 0.1 * eigen.eigenvalues()[2]) {
    const Vector3 line = eigen.eigenvectors().col(2);
    const Vector3 across = -(into - into.dot(line) * line);
    return across.norm() > 1e-6 ? std::optional<Vector3>(across.normalized()) : std::nullopt;
  }
  Vector3 normal = eigen.eigenvectors().col(0);
  if (normal.dot(contact.T_world_wrist.translation() - contact.p_world) < 0.0) normal = -normal;
  return normal;
}

void TouchedSurface::update(const ExplorationSession& session) {
  update(session, session.contacts().size(), session.freeSpace().size());
}

void TouchedSurface::update(const ExplorationSession& session, std::size_t contacts_end,
                            std::size_t free_space_end) {
  const std::vector<ContactPoint>& contacts = session.contacts();
  for (; contacts_taken_ < std::min(contacts_end, contacts.size()); ++contacts_taken_) {
    const ContactPoint& contact = contacts[contacts_taken_];
    // The ellipsoid's mean axis: a contact is as uncertain along the surface's normal as
    // anywhere, and the process takes one sd per point.
    const double sd =
        contact.covariance_complete ? std::sqrt(contact.covariance.trace() / 3.0) : options_.fallback_sd_m;
    contacts_by_cell_[cellKey(contact.p_world)].push_back(contact_points_.size());
    contact_points_.push_back(contact.p_world);
    surface_.addContact(contact.p_world, sd, normalFromNeighbours(contact));
  }
  const std::vector<FreeSpacePoint>& free_space = session.freeSpace();
  for (; free_space_seen_ < std::min(free_space_end, free_space.size()); ++free_space_seen_) {
    const Vector3& p = free_space[free_space_seen_].p_world;
    bool near = false;
    // Only the last few: a fingertip's path comes back near itself seldom within a session's
    // minute, and a full search would cost as much as the process's update.
    for (std::size_t i = free_kept_.size() > 64 ? free_kept_.size() - 64 : 0; i < free_kept_.size() && !near;
         ++i)
      near = (free_kept_[i] - p).norm() < options_.free_space_spacing_m;
    if (near) continue;
    free_kept_.push_back(p);
    surface_.addFreeSpace(p);
    ++free_points_kept_;
  }
}

}  // namespace hx::explore
