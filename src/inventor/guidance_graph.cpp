// SPDX-License-Identifier: MIT
#include "inventor/guidance_graph.h"

#include <Inventor/nodes/SoCone.h>
#include <Inventor/nodes/SoCylinder.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoSphere.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/nodes/SoTransform.h>

#include <array>

#include "inventor/shape_graph.h"

namespace hx::inventor {

namespace {

constexpr float kMarkerRadius_m = 0.004f;
constexpr float kArrowLength_m = 0.04f;

// A node placed at p with its +y axis along `along`.
SoTransform* placed(const Vector3& p, const Vector3& along) {
  auto* transform = new SoTransform;
  transform->translation.setValue(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                  static_cast<float>(p.z()));
  const Quaternion q = Quaternion::FromTwoVectors(Vector3::UnitY(), along.normalized());
  transform->rotation.setValue(static_cast<float>(q.x()), static_cast<float>(q.y()),
                               static_cast<float>(q.z()), static_cast<float>(q.w()));
  return transform;
}

}  // namespace

GuidanceGraph::GuidanceGraph()
    : root_(new SoSeparator), switch_(new SoSwitch), surface_(new SoSeparator), marker_(new SoSeparator) {
  root_->addChild(switch_);
  auto* all = new SoSeparator;
  all->addChild(surface_);
  all->addChild(marker_);
  switch_->addChild(all);
  switch_->whichChild = 0;
}

void GuidanceGraph::showSurface(const TriangleMesh& mesh_world, const std::vector<double>& vertex_sd_m,
                                double tolerance_m) {
  surface_->removeAllChildren();
  known_triangles_ = unknown_triangles_ = 0;
  if (vertex_sd_m.size() != mesh_world.vertices.size()) return;
  // Each triangle by its least sure corner: known, unsure (up to three tolerances), unknown.
  std::array<TriangleMesh, 3> by_class;
  for (const auto& t : mesh_world.triangles) {
    const double sd = std::max({vertex_sd_m[t[0]], vertex_sd_m[t[1]], vertex_sd_m[t[2]]});
    const int kind = sd <= tolerance_m ? 0 : sd <= 3.0 * tolerance_m ? 1 : 2;
    TriangleMesh& mesh = by_class[kind];
    const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
    for (const std::uint32_t v : t) mesh.vertices.push_back(mesh_world.vertices[v]);
    mesh.triangles.push_back({offset, offset + 1, offset + 2});
    (kind == 0 ? known_triangles_ : unknown_triangles_) += 1;
  }
  const std::array<Eigen::Vector3f, 3> colours{Eigen::Vector3f(0.2f, 0.75f, 0.3f),
                                               Eigen::Vector3f(0.95f, 0.7f, 0.1f),
                                               Eigen::Vector3f(0.9f, 0.2f, 0.15f)};
  for (int kind = 0; kind < 3; ++kind)
    if (!by_class[kind].triangles.empty())
      surface_->addChild(makeSurface(by_class[kind], colours[kind], 0.35f).get());
}

void GuidanceGraph::showMarker(const std::optional<Vector3>& p_world, const Vector3& normal_world) {
  marker_->removeAllChildren();
  marker_shown_ = p_world.has_value();
  if (!p_world) return;
  auto* material = new SoMaterial;
  material->diffuseColor.setValue(1.0f, 0.45f, 0.0f);
  material->emissiveColor.setValue(0.5f, 0.2f, 0.0f);
  marker_->addChild(material);
  auto* ball = new SoSeparator;
  ball->addChild(placed(*p_world, normal_world));
  auto* sphere = new SoSphere;
  sphere->radius = kMarkerRadius_m;
  ball->addChild(sphere);
  marker_->addChild(ball);
  // The arrow comes in against the normal: its shaft outside, its head at the marker.
  const Vector3 n = normal_world.normalized();
  auto* shaft = new SoSeparator;
  shaft->addChild(placed(*p_world + n * (kMarkerRadius_m + 0.012 + 0.5 * (kArrowLength_m - 0.012)), -n));
  auto* cylinder = new SoCylinder;
  cylinder->radius = 0.0012f;
  cylinder->height = kArrowLength_m - 0.012f;
  shaft->addChild(cylinder);
  marker_->addChild(shaft);
  auto* head = new SoSeparator;
  head->addChild(placed(*p_world + n * (kMarkerRadius_m + 0.006), -n));
  auto* cone = new SoCone;
  cone->bottomRadius = 0.004f;
  cone->height = 0.012f;
  head->addChild(cone);
  marker_->addChild(head);
}

void GuidanceGraph::setVisible(bool visible) {
  visible_ = visible;
  switch_->whichChild = visible ? 0 : SO_SWITCH_NONE;
}

}  // namespace hx::inventor
