// SPDX-License-Identifier: MIT
#include "shape/nearest_points.h"

#include <limits>
#include <nanoflann.hpp>

namespace hx::shape {

struct NearestPoints::Tree {
  // nanoflann's dataset interface over our points: it calls these by these names.
  // NOLINTBEGIN(readability-identifier-naming)
  struct Points {
    std::vector<Vector3> points;
    std::size_t kdtree_get_point_count() const { return points.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dimension) const {
      return points[i][static_cast<Eigen::Index>(dimension)];
    }
    template <class Box>
    bool kdtree_get_bbox(Box& /*unused*/) const {
      return false;  // nanoflann computes the bounding box itself
    }
  };
  // NOLINTEND(readability-identifier-naming)
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Points>, Points, 3,
                                                    std::size_t>;

  explicit Tree(std::vector<Vector3> p)
      : data{std::move(p)}, index(3, data, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    index.buildIndex();
  }
  Points data;
  Index index;
};

NearestPoints::NearestPoints(std::vector<Vector3> points)
    : tree_(std::make_unique<Tree>(std::move(points))) {}
NearestPoints::~NearestPoints() = default;
NearestPoints::NearestPoints(NearestPoints&&) noexcept = default;
NearestPoints& NearestPoints::operator=(NearestPoints&&) noexcept = default;

std::size_t NearestPoints::size() const { return tree_->data.points.size(); }

double NearestPoints::distance(const Vector3& query, std::size_t nth) const {
  if (nth == 0 || tree_->data.points.size() < nth) return std::numeric_limits<double>::infinity();
  if (nth == 1) {
    std::size_t nearest = 0;
    double distance_squared = 0.0;
    tree_->index.knnSearch(query.data(), 1, &nearest, &distance_squared);
    return std::sqrt(distance_squared);
  }
  std::vector<std::size_t> indices(nth);
  std::vector<double> distances_squared(nth);
  tree_->index.knnSearch(query.data(), nth, indices.data(), distances_squared.data());
  return std::sqrt(distances_squared.back());
}

}  // namespace hx::shape
