// SPDX-License-Identifier: MIT
#include "explore/contact_cloud.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/units.h"

namespace hx::explore {
namespace {

// The covariance's six entries as the files name them, with their row and column.
struct CovarianceEntry {
  const char* name;
  int row, col;
};
constexpr CovarianceEntry kCovarianceEntries[] = {{"cov_xx_mm2", 0, 0}, {"cov_xy_mm2", 0, 1},
                                                  {"cov_xz_mm2", 0, 2}, {"cov_yy_mm2", 1, 1},
                                                  {"cov_yz_mm2", 1, 2}, {"cov_zz_mm2", 2, 2}};
constexpr double kMm2PerM2 = mToMm(1.0) * mToMm(1.0);

}  // namespace

double longestAxisSd(const Matrix3& covariance) {
  const double largest =
      Eigen::SelfAdjointEigenSolver<Matrix3>(covariance, Eigen::EigenvaluesOnly).eigenvalues()[2];
  return std::sqrt(std::max(largest, 0.0));
}

ContactCloud ContactCloud::fromPointCloud(const PointCloud& cloud) {
  const auto scalar = [&cloud](const char* name) -> const std::vector<double>* {
    const auto found = cloud.scalars.find(name);
    return found != cloud.scalars.end() && found->second.size() == cloud.size() ? &found->second : nullptr;
  };
  const std::vector<double>* finger = scalar("finger");
  const std::vector<double>* time_s = scalar("time_s");
  const std::vector<double>* quality = scalar("quality");
  std::vector<const std::vector<double>*> covariance;
  for (const CovarianceEntry& entry : kCovarianceEntries) {
    if (const std::vector<double>* values = scalar(entry.name)) covariance.push_back(values);
  }
  if (covariance.size() != std::size(kCovarianceEntries)) covariance.clear();
  ContactCloud result;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    CloudPoint point;
    point.p_world = cloud.positions[i];
    if (finger != nullptr && std::isfinite((*finger)[i]) && (*finger)[i] >= 0 &&
        (*finger)[i] < hand::kFingerCount) {
      point.finger = static_cast<int>((*finger)[i]);
    }
    if (time_s != nullptr) point.time_s = (*time_s)[i];
    if (quality != nullptr) point.quality = (*quality)[i];
    if (!covariance.empty()) {
      Matrix3 m2;
      for (std::size_t k = 0; k < covariance.size(); ++k) {
        const CovarianceEntry& entry = kCovarianceEntries[k];
        m2(entry.row, entry.col) = m2(entry.col, entry.row) = (*covariance[k])[i] / kMm2PerM2;
      }
      if (m2.allFinite()) point.covariance = m2;
    }
    result.append(point);
  }
  return result;
}

void ContactCloud::append(const CloudPoint& point) {
  points_.push_back(point);
  deleted_.push_back(false);
  ++kept_count_;
}

namespace {

CloudPoint cloudPointOf(const ContactPoint& contact) {
  return {contact.p_world, static_cast<int>(contact.finger), contact.time.seconds(), contact.quality,
          contact.covariance_complete ? std::optional<Matrix3>(contact.covariance) : std::nullopt};
}

}  // namespace

void ContactCloud::appendContacts(const std::vector<ContactPoint>& contacts, std::size_t first) {
  for (std::size_t i = first; i < contacts.size(); ++i) append(cloudPointOf(contacts[i]));
}

void ContactCloud::moveContacts(const std::vector<ContactPoint>& contacts) {
  for (std::size_t i = 0; i < std::min(points_.size(), contacts.size()); ++i)
    points_[i] = cloudPointOf(contacts[i]);
}

void ContactCloud::clear() {
  points_.clear();
  deleted_.clear();
  kept_count_ = 0;
}

std::vector<std::size_t> ContactCloud::remove(const std::vector<std::size_t>& indices) {
  std::vector<std::size_t> removed;
  for (std::size_t index : indices) {
    if (index < points_.size() && !deleted_[index]) {
      deleted_[index] = true;
      removed.push_back(index);
    }
  }
  kept_count_ -= removed.size();
  return removed;
}

void ContactCloud::restore(const std::vector<std::size_t>& indices) {
  for (std::size_t index : indices) {
    if (index < points_.size() && deleted_[index]) {
      deleted_[index] = false;
      ++kept_count_;
    }
  }
}

std::vector<std::size_t> ContactCloud::keptIndices() const {
  std::vector<std::size_t> kept;
  kept.reserve(kept_count_);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!deleted_[i]) kept.push_back(i);
  }
  return kept;
}

std::vector<Vector3> ContactCloud::keptPositions() const {
  std::vector<Vector3> kept;
  kept.reserve(kept_count_);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!deleted_[i]) kept.push_back(points_[i].p_world);
  }
  return kept;
}

PointCloud ContactCloud::exportCloud(const std::vector<Segment>& truth) const {
  PointCloud cloud;
  bool any_finger = false, any_time = false, any_quality = false, all_covariances = kept_count_ > 0;
  for (std::size_t i : keptIndices()) {
    const CloudPoint& point = points_[i];
    any_finger |= point.finger >= 0;
    any_time |= std::isfinite(point.time_s);
    any_quality |= std::isfinite(point.quality);
    all_covariances &= point.covariance.has_value();
  }
  for (std::size_t i : keptIndices()) {
    const CloudPoint& point = points_[i];
    cloud.positions.push_back(point.p_world);
    if (any_finger) cloud.scalars["finger"].push_back(point.finger);
    if (any_time) cloud.scalars["time_s"].push_back(point.time_s);
    if (any_quality) cloud.scalars["quality"].push_back(point.quality);
    // A covariance only where every point has one: a reader sees the whole cloud's or none.
    if (all_covariances) {
      const Matrix3& m2 = *point.covariance;
      for (const CovarianceEntry& entry : kCovarianceEntries)
        cloud.scalars[entry.name].push_back(kMm2PerM2 * m2(entry.row, entry.col));
      cloud.scalars["sd_max_mm"].push_back(mToMm(longestAxisSd(m2)));
    }
  }
  const PlaneFit plane = fitPlane(cloud.positions);
  if (plane.valid) {
    for (double d : plane.signed_distances_m) cloud.scalars["signed_distance_mm"].push_back(mToMm(d));
  }
  if (!truth.empty()) {
    for (double d : truthError(cloud.positions, truth).distances_m)
      cloud.scalars["truth_error_mm"].push_back(mToMm(d));
  }
  return cloud;
}

}  // namespace hx::explore
