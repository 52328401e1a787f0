// SPDX-License-Identifier: MIT
/// @file The nearest of a fixed set of points to any query: a k-d tree (nanoflann), for the
/// distances between sampled surfaces and clouds.
#pragma once

#include <memory>
#include <vector>

#include "core/transform.h"

namespace hx::shape {

class NearestPoints {
 public:
  explicit NearestPoints(std::vector<Vector3> points);
  ~NearestPoints();
  NearestPoints(NearestPoints&&) noexcept;
  NearestPoints& operator=(NearestPoints&&) noexcept;

  /// The distance from `query` to the nearest of the points (the `nth` nearest: 2 for a
  /// point of the set itself, which is its own nearest); infinity when there are too few.
  double distance(const Vector3& query, std::size_t nth = 1) const;
  std::size_t size() const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace hx::shape
