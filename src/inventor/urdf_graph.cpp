// SPDX-License-Identifier: MIT
#include "inventor/urdf_graph.h"

#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoCylinder.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoScale.h>
#include <Inventor/nodes/SoSphere.h>
#include <Inventor/nodes/SoTransform.h>

#include <numbers>

#include "core/error.h"
#include "inventor/coin.h"
#include "inventor/hand_graph.h"
#include "inventor/sb_convert.h"
#include "inventor/shape_graph.h"
#include "io/mesh_import.h"

namespace hx::inventor {
namespace {

const Vector3 kDefaultColour(0.72, 0.74, 0.78);  // brushed metal, for links without a material

SoMaterial* materialOf(const Vector3& rgb) {
  auto* material = new SoMaterial;
  material->diffuseColor.setValue(static_cast<float>(rgb.x()), static_cast<float>(rgb.y()),
                                  static_cast<float>(rgb.z()));
  material->specularColor.setValue(0.3f, 0.3f, 0.3f);
  material->shininess = 0.4f;
  return material;
}

SoTransform* placement(const Transform3& T) {
  auto* transform = new SoTransform;
  transform->translation = toSb(Vector3(T.translation()));
  transform->rotation = toSb(Quaternion(T.linear()));
  return transform;
}

SoNode* cube(const Vector3& size_m) {
  auto* box = new SoCube;
  box->width = static_cast<float>(size_m.x());
  box->height = static_cast<float>(size_m.y());
  box->depth = static_cast<float>(size_m.z());
  return box;
}

// A URDF cylinder stands on its z axis, Coin's on y: turn y onto z.
SoSeparator* cylinder(double radius_m, double length_m) {
  auto* separator = new SoSeparator;
  auto* y_onto_z = new SoTransform;
  y_onto_z->rotation.setValue(SbVec3f(1, 0, 0), static_cast<float>(std::numbers::pi / 2));
  separator->addChild(y_onto_z);
  auto* shape = new SoCylinder;
  shape->radius = static_cast<float>(radius_m);
  shape->height = static_cast<float>(length_m);
  separator->addChild(shape);
  return separator;
}

SoNode* meshNode(const hand::UrdfVisual& visual, const Vector3& rgb) {
  const std::string extension = visual.mesh_file.extension().string();
  auto* separator = new SoSeparator;
  auto* scale = new SoScale;
  scale->scaleFactor = toSb(visual.mesh_scale);
  separator->addChild(scale);
  if (extension == ".iv" || extension == ".wrl" || extension == ".IV" || extension == ".WRL") {
    separator->addChild(readInventorFile(visual.mesh_file).get());
  } else {
    const NodeRef<SoSeparator> surface =
        makeSurface(io::importMesh(visual.mesh_file), rgb.cast<float>(), 0.0f);
    separator->addChild(surface.get());
  }
  return separator;
}

// The box around a link as its frames show it: its own origin and its children's, at least
// 10 mm on a side, for a mesh that cannot be drawn.
SoSeparator* linkBox(const hand::HandModel& model, int frame) {
  Vector3 low = Vector3::Zero(), high = Vector3::Zero();
  for (const hand::Frame& child : model.frames()) {
    if (child.parent != frame) continue;
    low = low.cwiseMin(child.offset.translation());
    high = high.cwiseMax(child.offset.translation());
  }
  const Vector3 size = (high - low).cwiseMax(Vector3::Constant(0.01));
  auto* separator = new SoSeparator;
  separator->addChild(placement(makeTransform(Quaternion::Identity(), 0.5 * (low + high))));
  separator->addChild(cube(size));
  return separator;
}

SoSeparator* visualNode(const hand::UrdfHand& hand, const hand::UrdfVisual& visual,
                        std::vector<std::string>& warnings) {
  auto* separator = new SoSeparator;
  const Vector3 rgb = visual.rgb.value_or(kDefaultColour);
  separator->addChild(materialOf(rgb));
  separator->addChild(placement(visual.T_link_visual));
  switch (visual.shape) {
    case hand::UrdfVisual::Shape::kBox:
      separator->addChild(cube(visual.size_m));
      break;
    case hand::UrdfVisual::Shape::kCylinder:
      separator->addChild(cylinder(visual.size_m.x(), visual.size_m.z()));
      break;
    case hand::UrdfVisual::Shape::kSphere: {
      auto* sphere = new SoSphere;
      sphere->radius = static_cast<float>(visual.size_m.x());
      separator->addChild(sphere);
      break;
    }
    case hand::UrdfVisual::Shape::kMesh: {
      const std::string& link = hand.model.frames()[visual.frame].name;
      try {
        if (!std::filesystem::exists(visual.mesh_file))
          throw FileError({visual.mesh_file, {}, {}}, "does not exist");
        separator->addChild(meshNode(visual, rgb));
      } catch (const FileError& error) {
        warnings.push_back("the mesh '" + visual.mesh_uri + "' of link '" + link +
                           "' is drawn as the link's box: " + error.what());
        separator->removeAllChildren();
        separator->addChild(materialOf(rgb));
        separator->addChild(linkBox(hand.model, visual.frame));
      }
      break;
    }
  }
  return separator;
}

}  // namespace

UrdfHandGraph makeUrdfHandGraph(const hand::UrdfHand& hand) {
  ensureCoinInitialized();
  const hand::HandModel& model = hand.model;
  UrdfHandGraph drawn{NodeRef<SoSeparator>(new SoSeparator), {}};
  drawn.graph->setName("hand");
  std::vector<SoSeparator*> separators;
  for (std::size_t i = 0; i < model.frames().size(); ++i) {
    const hand::Frame& frame = model.frames()[i];
    auto* separator = new SoSeparator;
    SoTransform* transform = placement(frame.offset);
    transform->setName(coinName(frame.name).c_str());
    separator->addChild(transform);
    for (const hand::UrdfVisual& visual : hand.visuals) {
      if (visual.frame == static_cast<int>(i)) separator->addChild(visualNode(hand, visual, drawn.warnings));
    }
    for (hand::Finger finger : hand::kAllFingers) {
      if (model.fingertipFrame(finger) == static_cast<int>(i)) separator->addChild(makeFingertipMark(0.002));
    }
    (frame.parent < 0 ? drawn.graph.get() : separators[frame.parent])->addChild(separator);
    separators.push_back(separator);
  }
  return drawn;
}

}  // namespace hx::inventor
