// SPDX-License-Identifier: MIT
#include "surface/gp_surface.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

namespace hx::surface {

double SurfacePrediction::sd_m() const { return std::sqrt(std::max(variance_m2, 0.0)); }

GpSurface::GpSurface(const GpSurfaceOptions& options) : options_(options) {}

GpSurface::CellKey GpSurface::cellOf(const Vector3& x) const {
  return {static_cast<int>(std::floor(x.x() / options_.cell_m)),
          static_cast<int>(std::floor(x.y() / options_.cell_m)),
          static_cast<int>(std::floor(x.z() / options_.cell_m))};
}

// Beyond four length scales an observation weighs less than 3e-4 of a near one: the mean
// reads only the observations within that reach.
constexpr double kReachInLengthScales = 4.0;
constexpr double kKnownInLengthScales = 1.2;

GpSurface::CellKey GpSurface::reachOf(const Vector3& x) const {
  const double reach = kReachInLengthScales * options_.length_scale_m;
  return {static_cast<int>(std::floor(x.x() / reach)), static_cast<int>(std::floor(x.y() / reach)),
          static_cast<int>(std::floor(x.z() / reach))};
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
  add({p_world, 0.0, sd_m, true});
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
  cell.near[reachOf(added.p_world)].push_back(n);

  Eigen::VectorXd residual(n + 1);
  for (Eigen::Index i = 0; i <= n; ++i)
    residual[i] = observations_[cell.members[static_cast<std::size_t>(i)]].value_m - options_.prior_mean_m;
  const auto L = cell.factor.topLeftCorner(n + 1, n + 1).triangularView<Eigen::Lower>();
  cell.weights = L.transpose().solve(L.solve(residual));
}

SurfacePrediction GpSurface::predictIn(const Cell& cell, const Vector3& x) const {
  const auto n = static_cast<Eigen::Index>(cell.members.size());
  Eigen::VectorXd k(n);
  for (Eigen::Index i = 0; i < n; ++i)
    k[i] = kernel(observations_[cell.members[static_cast<std::size_t>(i)]].p_world, x);
  SurfacePrediction prediction;
  prediction.mean_m = options_.prior_mean_m + k.dot(cell.weights);
  prediction.variance_m2 = options_.prior_sd_m * options_.prior_sd_m;
  prediction.variance_m2 -=
      cell.factor.topLeftCorner(n, n).triangularView<Eigen::Lower>().solve(k).squaredNorm();
  return prediction;
}

SurfacePrediction GpSurface::predict(const Vector3& x_world) const {
  const auto cell = cells_.find(cellOf(x_world));
  if (cell == cells_.end()) return {options_.prior_mean_m, options_.prior_sd_m * options_.prior_sd_m};
  return predictIn(cell->second, x_world);
}

void GpSurface::gatherNear(const Cell& cell, const CellKey& home, NearRows& near) const {
  near.cell = &cell;
  near.home = home;
  near.p.clear();
  near.weight.clear();
  near.on_surface.clear();
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        const auto rows = cell.near.find({home[0] + dx, home[1] + dy, home[2] + dz});
        if (rows == cell.near.end()) continue;
        for (Eigen::Index i : rows->second) {
          const SurfaceObservation& observation = observations_[cell.members[static_cast<std::size_t>(i)]];
          near.p.push_back(observation.p_world);
          near.weight.push_back(cell.weights[i]);
          near.on_surface.push_back(observation.on_surface ? 1 : 0);
        }
      }
    }
  }
}

double GpSurface::knownMean(const Vector3& x, NearRows& near) const {
  const auto cell = cells_.find(cellOf(x));
  if (cell == cells_.end()) return std::numeric_limits<double>::quiet_NaN();
  const CellKey home = reachOf(x);
  if (near.cell != &cell->second || near.home != home) gatherNear(cell->second, home, near);
  const double l2 = options_.length_scale_m * options_.length_scale_m;
  const double reach2 = kReachInLengthScales * kReachInLengthScales * l2;
  // Further than this from every contact the surface is unknown, whatever the mean says: a
  // large object's inside, where the mean goes back to its prior, is not outside it.
  const double known2 = kKnownInLengthScales * kKnownInLengthScales * l2;
  // Whether it is known first: that costs no exponential, and many corners are not.
  bool known = false;
  for (std::size_t i = 0; i < near.p.size() && !known; ++i)
    known = near.on_surface[i] != 0 && (near.p[i] - x).squaredNorm() < known2;
  if (!known) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (std::size_t i = 0; i < near.p.size(); ++i) {
    const double d2 = (near.p[i] - x).squaredNorm();
    if (d2 < reach2) sum += near.weight[i] * std::exp(-0.5 * d2 / l2);
  }
  return options_.prior_mean_m + options_.prior_sd_m * options_.prior_sd_m * sum;
}

void GpSurface::sampleMean(ScalarGrid& grid) const {
  const std::size_t corners = static_cast<std::size_t>(grid.size[0]) * grid.size[1] * grid.size[2];
  grid.values.assign(corners, std::numeric_limits<double>::quiet_NaN());
  if (corners == 0) return;
  std::vector<bool> done(corners, false);
  NearRows near;
  const auto value = [&](int i, int j, int k) {
    const std::size_t at = grid.index(i, j, k);
    if (!done[at]) {
      grid.values[at] = knownMean(grid.point(i, j, k), near);
      done[at] = true;
    }
    return grid.values[at];
  };
  // A box of corners is split in halves until its corners are neighbours, except where all its
  // corners are unknown (it stays so) or all further from the level than the mean can climb
  // across it (it is filled in between): only near the surface is every corner computed.
  const std::function<void(std::array<int, 2>, std::array<int, 2>, std::array<int, 2>)> refine =
      [&](std::array<int, 2> is, std::array<int, 2> js, std::array<int, 2> ks) {
        std::array<double, 8> v{};
        bool all_unknown = true, all_above = true, all_below = true;
        // Near the surface the mean climbs like a distance, a metre per metre; half again for safety.
        const double far = 1.5 * grid.spacing * std::hypot(is[1] - is[0], js[1] - js[0], ks[1] - ks[0]);
        for (int c = 0; c < 8; ++c) {
          v[c] = value(is[c & 1], js[(c >> 1) & 1], ks[(c >> 2) & 1]);
          all_unknown = all_unknown && std::isnan(v[c]);
          all_above = all_above && v[c] > far;
          all_below = all_below && v[c] < -far;
        }
        if (all_unknown || all_above || all_below) {
          for (int k = ks[0]; k <= ks[1]; ++k) {
            for (int j = js[0]; j <= js[1]; ++j) {
              for (int i = is[0]; i <= is[1]; ++i) {
                const std::size_t at = grid.index(i, j, k);
                if (done[at]) continue;
                done[at] = true;
                if (all_unknown) continue;  // stays NaN
                // Trilinear between the box's corners: the same side of the level throughout.
                const double u = is[1] > is[0] ? static_cast<double>(i - is[0]) / (is[1] - is[0]) : 0.0;
                const double w = js[1] > js[0] ? static_cast<double>(j - js[0]) / (js[1] - js[0]) : 0.0;
                const double t = ks[1] > ks[0] ? static_cast<double>(k - ks[0]) / (ks[1] - ks[0]) : 0.0;
                double sum = 0.0;
                for (int c = 0; c < 8; ++c)
                  sum += v[c] * ((c & 1) ? u : 1 - u) * (((c >> 1) & 1) ? w : 1 - w) *
                         (((c >> 2) & 1) ? t : 1 - t);
                grid.values[at] = sum;
              }
            }
          }
          return;
        }
        const auto halves = [](std::array<int, 2> range) {
          const int middle = (range[0] + range[1]) / 2;
          return range[1] - range[0] > 1
                     ? std::vector<std::array<int, 2>>{{range[0], middle}, {middle, range[1]}}
                     : std::vector<std::array<int, 2>>{range};
        };
        const auto hi = halves(is), hj = halves(js), hk = halves(ks);
        if (hi.size() == 1 && hj.size() == 1 && hk.size() == 1) return;  // neighbours: all computed
        for (const auto& ki : hk)
          for (const auto& ji : hj)
            for (const auto& ii : hi) refine(ii, ji, ki);
      };
  // Boxes of kStep corners to start with.
  constexpr int kStep = 4;
  for (int k = 0; k + 1 < grid.size[2]; k += kStep)
    for (int j = 0; j + 1 < grid.size[1]; j += kStep)
      for (int i = 0; i + 1 < grid.size[0]; i += kStep)
        refine({i, std::min(i + kStep, grid.size[0] - 1)}, {j, std::min(j + kStep, grid.size[1] - 1)},
               {k, std::min(k + kStep, grid.size[2] - 1)});
}

}  // namespace hx::surface
