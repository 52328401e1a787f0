// SPDX-License-Identifier: MIT
#include "inventor/shape_graph.h"

#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoIndexedFaceSet.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoShapeHints.h>
#include <Inventor/nodes/SoSwitch.h>

#include <array>

namespace hx::inventor {

NodeRef<SoSeparator> makeSurface(const TriangleMesh& mesh_world, const Eigen::Vector3f& colour,
                                 float transparency) {
  NodeRef<SoSeparator> surface(new SoSeparator);
  auto* hints = new SoShapeHints;
  // Lit from both sides: a translucent surface is seen from inside through its front.
  hints->vertexOrdering = SoShapeHints::UNKNOWN_ORDERING;
  hints->creaseAngle = 0.8f;  // smooth over a superquadric's facets, sharp at a box's edges
  surface->addChild(hints);
  auto* material = new SoMaterial;
  material->diffuseColor.setValue(colour.x(), colour.y(), colour.z());
  material->specularColor.setValue(0.25f, 0.25f, 0.25f);
  material->shininess = 0.3f;
  material->transparency = transparency;
  surface->addChild(material);
  auto* coordinates = new SoCoordinate3;
  coordinates->point.setNum(static_cast<int>(mesh_world.vertices.size()));
  SbVec3f* points = coordinates->point.startEditing();
  for (std::size_t i = 0; i < mesh_world.vertices.size(); ++i) {
    const Vector3& v = mesh_world.vertices[i];
    points[i].setValue(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
  }
  coordinates->point.finishEditing();
  surface->addChild(coordinates);
  auto* faces = new SoIndexedFaceSet;
  faces->coordIndex.setNum(static_cast<int>(4 * mesh_world.triangles.size()));
  int32_t* index = faces->coordIndex.startEditing();
  for (const auto& triangle : mesh_world.triangles) {
    for (std::uint32_t corner : triangle) *index++ = static_cast<int32_t>(corner);
    *index++ = SO_END_FACE_INDEX;
  }
  faces->coordIndex.finishEditing();
  surface->addChild(faces);
  return surface;
}

Eigen::Vector3f partColour(std::size_t index) {
  // Apart from the points' finger and distance colours, and from each other.
  static constexpr std::array<std::array<float, 3>, 6> kPalette{{{0.95f, 0.75f, 0.25f},
                                                                 {0.35f, 0.75f, 0.95f},
                                                                 {0.85f, 0.45f, 0.85f},
                                                                 {0.55f, 0.9f, 0.55f},
                                                                 {0.95f, 0.55f, 0.45f},
                                                                 {0.7f, 0.7f, 0.95f}}};
  const auto& rgb = kPalette[index % kPalette.size()];
  return {rgb[0], rgb[1], rgb[2]};
}

ShapeGraph::ShapeGraph() : root_(new SoSeparator) {
  root_->setName("fitted_shape");
  switch_ = new SoSwitch;
  switch_->whichChild = 0;
  parts_ = new SoSeparator;
  switch_->addChild(parts_);
  root_->addChild(switch_);
}

void ShapeGraph::show(const std::vector<TriangleMesh>& parts_world) {
  parts_->removeAllChildren();
  for (std::size_t k = 0; k < parts_world.size(); ++k) {
    parts_->addChild(makeSurface(parts_world[k], partColour(k), 0.55f).get());
  }
}

std::size_t ShapeGraph::partCount() const { return static_cast<std::size_t>(parts_->getNumChildren()); }

void ShapeGraph::setVisible(bool visible) { switch_->whichChild = visible ? 0 : SO_SWITCH_NONE; }

bool ShapeGraph::shown() const { return switch_->whichChild.getValue() == 0 && partCount() > 0; }

}  // namespace hx::inventor
