// SPDX-License-Identifier: MIT
#include "inventor/ellipsoid_graph.h"

#include <Eigen/Eigenvalues>
#include <Inventor/nodes/SoSwitch.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "inventor/shape_graph.h"

namespace hx::inventor {
namespace {

// The unit sphere as an octahedron whose faces are split twice, each new vertex pushed out to
// the sphere: 66 vertices, 128 triangles, round enough at a few millimetres.
TriangleMesh unitSphere() {
  TriangleMesh sphere;
  sphere.vertices = {Vector3::UnitX(),  -Vector3::UnitX(), Vector3::UnitY(),
                     -Vector3::UnitY(), Vector3::UnitZ(),  -Vector3::UnitZ()};
  sphere.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int split = 0; split < 2; ++split) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middles;
    const auto middle = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto [it, added] = middles.try_emplace(key, static_cast<std::uint32_t>(sphere.vertices.size()));
      if (added) sphere.vertices.push_back((sphere.vertices[a] + sphere.vertices[b]).normalized());
      return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> split_triangles;
    for (const auto& [a, b, c] : sphere.triangles) {
      const std::uint32_t ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
      split_triangles.insert(split_triangles.end(), {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}});
    }
    sphere.triangles = std::move(split_triangles);
  }
  return sphere;
}

}  // namespace

TriangleMesh ellipsoidMeshes(const std::vector<Vector3>& centres_world,
                             const std::vector<Matrix3>& covariances) {
  if (centres_world.size() != covariances.size())
    throw std::invalid_argument("ellipsoids: " + std::to_string(centres_world.size()) + " centres but " +
                                std::to_string(covariances.size()) + " covariances");
  static const TriangleMesh sphere = unitSphere();
  TriangleMesh meshes;
  meshes.vertices.reserve(sphere.vertices.size() * centres_world.size());
  meshes.triangles.reserve(sphere.triangles.size() * centres_world.size());
  for (std::size_t i = 0; i < centres_world.size(); ++i) {
    // x = centre + V sqrt(chi2 L) u maps the unit sphere onto x' C^-1 x = chi2.
    const Eigen::SelfAdjointEigenSolver<Matrix3> eigen(covariances[i]);
    const Matrix3 stretch = eigen.eigenvectors() *
                            (kChiSquare3Dof95 * eigen.eigenvalues().cwiseMax(0.0)).cwiseSqrt().asDiagonal();
    // A mirror turns the faces inside out: keep the eigenvectors right-handed.
    const double handedness = eigen.eigenvectors().determinant() < 0 ? -1.0 : 1.0;
    const auto offset = static_cast<std::uint32_t>(meshes.vertices.size());
    for (const Vector3& u : sphere.vertices)
      meshes.vertices.push_back(centres_world[i] + stretch * (handedness * u));
    for (const auto& t : sphere.triangles)
      meshes.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return meshes;
}

EllipsoidGraph::EllipsoidGraph() : root_(new SoSeparator), switch_(new SoSwitch) {
  root_->addChild(switch_);
  switch_->whichChild = SO_SWITCH_NONE;
}

void EllipsoidGraph::show(const std::vector<Vector3>& centres_world,
                          const std::vector<Matrix3>& covariances) {
  switch_->removeAllChildren();
  size_ = centres_world.size();
  if (size_ == 0) return;
  // Pale and see-through, so the points inside stay visible.
  switch_->addChild(
      makeSurface(ellipsoidMeshes(centres_world, covariances), {0.55f, 0.75f, 1.0f}, 0.7f).get());
  switch_->whichChild = visible_ ? 0 : SO_SWITCH_NONE;
}

void EllipsoidGraph::setVisible(bool visible) {
  visible_ = visible;
  switch_->whichChild = visible_ && size_ > 0 ? 0 : SO_SWITCH_NONE;
}

}  // namespace hx::inventor
