// SPDX-License-Identifier: MIT
/// @file What the contacts say of a surface, and how sure they are: a Gaussian-process
/// implicit surface.
///
/// The unknown function f(x) is about the signed distance to the surface: zero on it, positive
/// outside the object. Its prior is a squared-exponential Gaussian process whose mean is
/// `prior_mean_m` (outside: where nothing was touched, no surface is assumed) and whose spread
/// is `prior_sd_m`. A contact observes f = 0 at its point, with its own uncertainty; given the
/// surface's outward normal there (the fingertip pad's axis), it also observes f = +-offset a
/// little outside and inside. A point the finger passed through without touching anything is
/// free space: f there is positive, observed as `free_space_m` give or take as much.
///
/// The process is local so that it stays fast as contacts accumulate: space is cut into cubic
/// cells, and each cell's process holds the observations in it and in half a cell round it.
/// Adding one updates the Cholesky factor of each cell it falls in by one row, O(n^2); a
/// prediction uses its cell's process. Contacts closer than `merge_m` to a kept one add
/// nothing the surface does not know, and are counted but not kept.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/transform.h"
#include "surface/iso_surface.h"

namespace hx::surface {

struct GpSurfaceOptions {
  double length_scale_m = 0.01;  ///< the kernel's reach
  double prior_sd_m = 0.02;      ///< how far f may be from its prior mean before any contact
  double prior_mean_m = 0.02;    ///< f where nothing is known: outside
  double normal_offset_m = 0.006;
  double normal_sd_rad = 0.3;  ///< the pad's axis against the surface's true normal
  double free_space_m = 0.01;  ///< f observed at free space, with as much sd
  double cell_m = 0.04;
  double merge_m = 0.003;
};

/// One observation of f.
struct SurfaceObservation {
  Vector3 p_world = Vector3::Zero();
  double value_m = 0.0;
  double sd_m = 0.0;
  bool on_surface = false;  ///< a contact itself, not a point off the surface or in free space
};

struct SurfacePrediction {
  double mean_m = 0.0;
  double variance_m2 = 0.0;
  double sd_m() const;
};

class GpSurface {
 public:
  explicit GpSurface(const GpSurfaceOptions& options = {});

  /// A contact at `p_world` whose position is uncertain by `sd_m` (per axis). With the
  /// surface's outward unit normal there, also a point outside and one inside.
  /// @return whether it was kept (false: within merge_m of a contact kept before).
  bool addContact(const Vector3& p_world, double sd_m,
                  const std::optional<Vector3>& normal_world = std::nullopt);
  /// A point a fingertip passed without touching.
  void addFreeSpace(const Vector3& p_world);
  void add(const SurfaceObservation& observation);

  /// f at `x`: its mean and variance.
  SurfacePrediction predict(const Vector3& x_world) const;
  /// The mean of f at every corner of `grid` (values replaced), for isoSurface(): NaN further
  /// than 1.2 length scales from every contact, so that what is unknown has no surface.
  void sampleMean(ScalarGrid& grid) const;

  std::size_t contactsKept() const { return contacts_kept_; }
  std::size_t contactsMerged() const { return contacts_merged_; }
  const std::vector<SurfaceObservation>& observations() const { return observations_; }
  const GpSurfaceOptions& options() const { return options_; }

 private:
  using CellKey = std::array<int, 3>;
  struct CellKeyHash {
    std::size_t operator()(const CellKey& key) const noexcept {
      // The three large primes of Teschner et al.'s spatial hash.
      return static_cast<std::size_t>(key[0]) * 73856093u ^ static_cast<std::size_t>(key[1]) * 19349663u ^
             static_cast<std::size_t>(key[2]) * 83492791u;
    }
  };
  template <typename Value>
  using CellMap = std::unordered_map<CellKey, Value, CellKeyHash>;
  struct Cell {
    std::vector<std::size_t> members;  ///< observations, in the order of the factor's rows
    Eigen::MatrixXd factor;            ///< lower Cholesky factor of K + noise, grown by rows
    Eigen::VectorXd weights;           ///< (K + noise)^-1 (y - prior mean)
    /// Rows by where their observation lies, in cubes of the mean's reach.
    CellMap<std::vector<Eigen::Index>> near;
  };
  /// A cell's observations in one cube of the mean's reach and its neighbours (all that can
  /// reach a point in it), laid out in a row for the mean's sum.
  struct NearRows {
    const Cell* cell = nullptr;
    CellKey home{};
    std::vector<Vector3> p;
    std::vector<double> weight;
    std::vector<char> on_surface;
  };
  CellKey cellOf(const Vector3& x) const;
  CellKey reachOf(const Vector3& x) const;
  void gatherNear(const Cell& cell, const CellKey& home, NearRows& near) const;
  /// The mean at x, NaN where unknown; `near` is gathered again only when x lies in another
  /// cube than the last, as neighbouring grid corners mostly do not.
  double knownMean(const Vector3& x, NearRows& near) const;
  double kernel(const Vector3& a, const Vector3& b) const;
  void addToCell(Cell& cell, std::size_t observation);
  SurfacePrediction predictIn(const Cell& cell, const Vector3& x) const;

  GpSurfaceOptions options_;
  std::vector<SurfaceObservation> observations_;
  CellMap<Cell> cells_;
  CellMap<std::vector<Vector3>> kept_contacts_;  // by merge_m cells, for merging
  std::size_t contacts_kept_ = 0, contacts_merged_ = 0;
};

}  // namespace hx::surface
