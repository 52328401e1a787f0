// SPDX-License-Identifier: MIT
/// @file The cloud a person inspects and edits: the contacts of a session, or the points of a
/// file made elsewhere, with deletions that can be undone; what is analysed and exported.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "core/point_cloud.h"
#include "explore/analysis.h"
#include "explore/exploration_session.h"

namespace hx::explore {

/// One point as the window shows it; what a file does not say is NaN (or finger -1).
struct CloudPoint {
  Vector3 p_world = Vector3::Zero();
  int finger = -1;  ///< hand::Finger, or -1 when unknown
  double time_s = std::numeric_limits<double>::quiet_NaN();
  double quality = std::numeric_limits<double>::quiet_NaN();
  /// How uncertain `p_world` is (m^2, world frame), when the session or the file says.
  std::optional<Matrix3> covariance = std::nullopt;
};

/// The standard deviation (m) along the longest axis of a covariance (m^2).
double longestAxisSd(const Matrix3& covariance);

class ContactCloud {
 public:
  /// Points of a file: the scalars `finger`, `time_s` and `quality` when it has them, and the
  /// covariance from `cov_xx_mm2` ... `cov_zz_mm2`.
  static ContactCloud fromPointCloud(const PointCloud& cloud);

  void append(const CloudPoint& point);
  /// `contacts[first..]`, in order; a point's index is then its contact's index.
  void appendContacts(const std::vector<ContactPoint>& contacts, std::size_t first = 0);
  /// The points that came from `contacts` where the contacts now are (a session closed by
  /// touches computes them again); deleted points stay deleted.
  void moveContacts(const std::vector<ContactPoint>& contacts);
  void clear();

  /// Every point ever appended, deleted or not; indices stay valid across deletions.
  std::size_t size() const { return points_.size(); }
  std::size_t keptCount() const { return kept_count_; }
  const CloudPoint& point(std::size_t index) const { return points_.at(index); }
  bool isDeleted(std::size_t index) const { return deleted_.at(index); }

  /// Deletes those of `indices` still kept; returns them, for undo.
  std::vector<std::size_t> remove(const std::vector<std::size_t>& indices);
  /// Brings deleted points back.
  void restore(const std::vector<std::size_t>& indices);

  /// The kept points' indices and positions, in order.
  std::vector<std::size_t> keptIndices() const;
  std::vector<Vector3> keptPositions() const;

  /// The kept points for the writers: finger, time_s and quality where known; where every
  /// kept point has a covariance, its six entries in mm^2 (cov_xx_mm2, cov_xy_mm2, cov_xz_mm2,
  /// cov_yy_mm2, cov_yz_mm2, cov_zz_mm2) and the standard deviation along its longest axis
  /// (sd_max_mm); the signed distance to their fitted plane (signed_distance_mm) and, given the
  /// true geometry, the distance to it (truth_error_mm).
  PointCloud exportCloud(const std::vector<Segment>& truth = {}) const;

 private:
  std::vector<CloudPoint> points_;
  std::vector<bool> deleted_;
  std::size_t kept_count_ = 0;
};

}  // namespace hx::explore
