// SPDX-License-Identifier: MIT
#include "surface/gp_surface.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace hx::surface {

double SurfacePrediction::sd_m() const { return std::sqrt(std::max(variance_m2, 0.0)); }

GpSurface::GpSurface(const GpSurfaceOptions& options) : options_(options) {}

GpSurface::CellKey GpSurface::cellOf(const Vector3& x) const {
  return {static_cast<int>(std::floor(x.x() / options_.cell_m)),
          static_cast<int>(std::floor(x.y() / options_.cell_m)),
          static_cast<int>(std::floor(x.z() / options_.cell_m))};
}

double GpSurface::kernel(const Vector3& a, const Vector3& b) const {
  return options_.prior_sd_m * options_.prior_sd_m *
         std::exp(-0.5 * (a - b).squaredNorm() / (options_.length_scale_m * options_.length_scale_m));
}

bool GpSurface::addContact(const Vector3& p_world, double sd_m, const std::optional<Vector3>& normal_world) {
  const double merge = options_.merge_m;
  const CellKey home{static_cast<int>(std::floor(p_world.x() / merge)),
                     static_cast<int>(std::floor(p_world.y() / merge)),
                     static_cast<int>(std::floor(p_world.z() / merge))};
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        const auto near = kept_contacts_.find({home[0] + dx, home[1] + dy, home[2] + dz});
        if (near == kept_contacts_.end()) continue;
        for (const Vector3& kept : near->second) {
          if ((kept - p_world).norm() < merge) {
            ++contacts_merged_;
            return false;
          }
        }
      }
    }
  }
  kept_contacts_[home].push_back(p_world);
  ++contacts_kept_;
  add({p_world, 0.0, sd_m});
  if (normal_world) {
    // Off the surface along the normal f is the offset, as certain as the contact, and as
    // uncertain again as the normal's direction moves the offset point.
    const double offset = options_.normal_offset_m;
    const double sd = std::hypot(sd_m, offset * options_.normal_sd_rad);
    add({p_world + offset * *normal_world, offset, sd});
    add({p_world - offset * *normal_world, -offset, sd});
  }
  return true;
}

void GpSurface::addFreeSpace(const Vector3& p_world) {
  add({p_world, options_.free_space_m, options_.free_space_m});
}

void GpSurface::add(const SurfaceObservation& observation) {
  const std::size_t index = observations_.size();
  observations_.push_back(observation);
  // Every cell whose reach (the cell and half a cell round it) holds the point.
  const double half = 0.5 * options_.cell_m;
  std::array<std::array<int, 2>, 3> range{};
  for (int axis = 0; axis < 3; ++axis) {
    range[axis] = {static_cast<int>(std::floor((observation.p_world[axis] - half) / options_.cell_m)),
                   static_cast<int>(std::floor((observation.p_world[axis] + half) / options_.cell_m))};
  }
  for (int i = range[0][0]; i <= range[0][1]; ++i)
    for (int j = range[1][0]; j <= range[1][1]; ++j)
      for (int k = range[2][0]; k <= range[2][1]; ++k) addToCell(cells_[{i, j, k}], index);
}

void GpSurface::addToCell(Cell& cell, std::size_t observation) {
  const SurfaceObservation& added = observations_[observation];
  const auto n = static_cast<Eigen::Index>(cell.members.size());
  if (cell.factor.rows() <= n) {
    // Room for twice as many rows, so that growing by one costs no copy most of the time.
    Eigen::MatrixXd grown =
        Eigen::MatrixXd::Zero(std::max<Eigen::Index>(16, 2 * n), std::max<Eigen::Index>(16, 2 * n));
    grown.topLeftCorner(n, n) = cell.factor.topLeftCorner(n, n);
    cell.factor = std::move(grown);
  }
  Eigen::VectorXd k(n);
  for (Eigen::Index i = 0; i < n; ++i)
    k[i] = kernel(observations_[cell.members[static_cast<std::size_t>(i)]].p_world, added.p_world);
  const Eigen::VectorXd row = cell.factor.topLeftCorner(n, n).triangularView<Eigen::Lower>().solve(k);
  const double prior = options_.prior_sd_m * options_.prior_sd_m;
  // A point the others already fix leaves almost nothing new: keep the factor positive.
  const double diagonal = std::max(prior + added.sd_m * added.sd_m - row.squaredNorm(), 1e-9 * prior);
  cell.factor.block(n, 0, 1, n) = row.transpose();
  cell.factor(n, n) = std::sqrt(diagonal);
  cell.members.push_back(observation);

  Eigen::VectorXd residual(n + 1);
  for (Eigen::Index i = 0; i <= n; ++i)
    residual[i] = observations_[cell.members[static_cast<std::size_t>(i)]].value_m - options_.prior_mean_m;
  const auto L = cell.factor.topLeftCorner(n + 1, n + 1).triangularView<Eigen::Lower>();
  cell.weights = L.transpose().solve(L.solve(residual));
}

SurfacePrediction GpSurface::predictIn(const Cell& cell, const Vector3& x, bool with_variance) const {
  const auto n = static_cast<Eigen::Index>(cell.members.size());
  Eigen::VectorXd k(n);
  for (Eigen::Index i = 0; i < n; ++i)
    k[i] = kernel(observations_[cell.members[static_cast<std::size_t>(i)]].p_world, x);
  SurfacePrediction prediction;
  prediction.mean_m = options_.prior_mean_m + k.dot(cell.weights);
  prediction.variance_m2 = options_.prior_sd_m * options_.prior_sd_m;
  if (with_variance) {
    prediction.variance_m2 -=
        cell.factor.topLeftCorner(n, n).triangularView<Eigen::Lower>().solve(k).squaredNorm();
  }
  return prediction;
}

SurfacePrediction GpSurface::predict(const Vector3& x_world) const {
  const auto cell = cells_.find(cellOf(x_world));
  if (cell == cells_.end()) return {options_.prior_mean_m, options_.prior_sd_m * options_.prior_sd_m};
  return predictIn(cell->second, x_world, true);
}

void GpSurface::sampleMean(ScalarGrid& grid) const {
  grid.values.resize(static_cast<std::size_t>(grid.size[0]) * grid.size[1] * grid.size[2]);
  for (int k = 0; k < grid.size[2]; ++k) {
    for (int j = 0; j < grid.size[1]; ++j) {
      for (int i = 0; i < grid.size[0]; ++i) {
        const Vector3 x = grid.point(i, j, k);
        const auto cell = cells_.find(cellOf(x));
        grid.values[grid.index(i, j, k)] =
            cell == cells_.end() ? options_.prior_mean_m : predictIn(cell->second, x, false).mean_m;
      }
    }
  }
}

}  // namespace hx::surface
