// SPDX-License-Identifier: MIT
#include "inventor/world_scene.h"

#include <Inventor/nodes/SoCone.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoCylinder.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoTransform.h>

#include <numbers>

#include "inventor/coin.h"
#include "inventor/shape_graph.h"
#include "inventor/unlit_lines.h"

namespace hx::inventor {

namespace {

// An arrow along +y of the given length (Coin's cylinders and cones stand on y).
SoSeparator* makeArrow(double length_m, const SbColor& colour) {
  auto* arrow = new SoSeparator;
  auto* material = new SoMaterial;
  material->diffuseColor.setValue(colour);
  arrow->addChild(material);
  const float shaft = static_cast<float>(0.8 * length_m);
  const float radius = static_cast<float>(0.02 * length_m);
  auto* to_shaft = new SoTransform;
  to_shaft->translation.setValue(0.0f, shaft / 2.0f, 0.0f);
  arrow->addChild(to_shaft);
  auto* cylinder = new SoCylinder;
  cylinder->radius = radius;
  cylinder->height = shaft;
  arrow->addChild(cylinder);
  auto* to_tip = new SoTransform;
  to_tip->translation.setValue(0.0f, static_cast<float>(0.5 * shaft + 0.1 * length_m), 0.0f);
  arrow->addChild(to_tip);
  auto* cone = new SoCone;
  cone->bottomRadius = 2.5f * radius;
  cone->height = static_cast<float>(0.2 * length_m);
  arrow->addChild(cone);
  return arrow;
}

}  // namespace

NodeRef<SoSeparator> makeAxes(double length_m) {
  ensureCoinInitialized();
  auto axes = makeNode<SoSeparator>();
  axes->setName("axes");
  const float half_pi = static_cast<float>(std::numbers::pi / 2.0);

  auto* x = new SoSeparator;
  auto* y_to_x = new SoTransform;
  y_to_x->rotation.setValue(SbVec3f(0.0f, 0.0f, 1.0f), -half_pi);
  x->addChild(y_to_x);
  x->addChild(makeArrow(length_m, SbColor(0.85f, 0.15f, 0.15f)));
  axes->addChild(x);

  axes->addChild(makeArrow(length_m, SbColor(0.15f, 0.7f, 0.15f)));

  auto* z = new SoSeparator;
  auto* y_to_z = new SoTransform;
  y_to_z->rotation.setValue(SbVec3f(1.0f, 0.0f, 0.0f), half_pi);
  z->addChild(y_to_z);
  z->addChild(makeArrow(length_m, SbColor(0.2f, 0.3f, 0.9f)));
  axes->addChild(z);
  return axes;
}

NodeRef<SoSeparator> makeWorldScene(const WorldSceneOptions& options) {
  ensureCoinInitialized();
  auto world = makeNode<SoSeparator>();
  world->setName("world");

  auto* table = new SoSeparator;
  table->setName("table");
  auto* wood = new SoMaterial;
  wood->diffuseColor.setValue(0.62f, 0.52f, 0.40f);
  // A little see-through: contacts that land under the top (a hand not yet calibrated to its
  // person puts them there) still show, dimmed.
  wood->transparency = 0.25f;
  table->addChild(wood);
  constexpr float kThickness = 0.02f;
  auto* below_plane = new SoTransform;
  below_plane->translation.setValue(0.0f, 0.0f, -kThickness / 2.0f);
  table->addChild(below_plane);
  auto* top = new SoCube;
  top->width = static_cast<float>(options.table_width_m);
  top->height = static_cast<float>(options.table_depth_m);
  top->depth = kThickness;
  table->addChild(top);
  world->addChild(table);

  world->addChild(makeAxes(options.axis_length_m).get());
  return world;
}

void lookAtTheTable(SoCamera& camera) {
  camera.position.setValue(0.30f, -0.42f, 0.36f);
  camera.pointAt(SbVec3f(-0.03f, 0.0f, 0.09f), SbVec3f(0.0f, 0.0f, 1.0f));
  camera.nearDistance = 0.01f;
  camera.farDistance = 10.0f;
  camera.focalDistance = 0.6f;
}

void lookAtTheObject(SoCamera& camera, const TriangleMesh& surface_world) {
  lookAtTheTable(camera);
  if (surface_world.vertices.empty()) return;
  const auto [low, high] = surface_world.bounds();
  const Vector3 centre = 0.5 * (low + high);
  // The object with a hand's reach about it, inside the camera's view cone (45 degrees).
  const double radius = 0.5 * (high - low).norm() + 0.08;
  const Vector3 from_table_view(0.33, -0.42, 0.27);
  const Vector3 position = centre + radius / std::sin(std::numbers::pi / 8.0) * from_table_view.normalized();
  camera.position.setValue(static_cast<float>(position.x()), static_cast<float>(position.y()),
                           static_cast<float>(position.z()));
  camera.pointAt(
      SbVec3f(static_cast<float>(centre.x()), static_cast<float>(centre.y()), static_cast<float>(centre.z())),
      SbVec3f(0.0f, 0.0f, 1.0f));
  camera.focalDistance = static_cast<float>((position - centre).norm());
}

NodeRef<SoSeparator> makeCameraFrustums(const vision::StereoRig& rig, const Transform3& T_world_left,
                                        double depth_m) {
  NodeRef<SoSeparator> frustums = makeUnlitGroup({0.75f, 0.8f, 0.9f});
  frustums->setName("camera_frustums");
  std::vector<Polyline> lines;
  const Transform3 T_world_right = T_world_left * rig.T_right_left.inverse();
  for (const auto& [camera, T_world_camera] :
       {std::pair{rig.left, T_world_left}, std::pair{rig.right, T_world_right}}) {
    // The image corners at the given depth, in the camera frame (x right, y down, z forward).
    Polyline far_rectangle;
    for (const auto& [u, v] :
         {std::pair{0.0, 0.0}, std::pair{double(camera.width), 0.0},
          std::pair{double(camera.width), double(camera.height)}, std::pair{0.0, double(camera.height)}}) {
      far_rectangle.push_back(
          T_world_camera *
          (Vector3((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0) * depth_m));
    }
    const Vector3 apex = T_world_camera.translation();
    for (const Vector3& corner : far_rectangle) lines.push_back({apex, corner});  // edges from the centre
    far_rectangle.push_back(far_rectangle.front());
    lines.push_back(far_rectangle);
  }
  addPolylines(*frustums, lines);
  return frustums;
}

NodeRef<SoSeparator> makeObjectScenery(const std::vector<Polyline>& edges_world, const vision::StereoRig& rig,
                                       const Transform3& T_world_left, const TriangleMesh& surface_world) {
  NodeRef<SoSeparator> scenery(new SoSeparator);
  scenery->setName("scenario_object");
  NodeRef<SoSeparator> lines = makeUnlitGroup({0.1f, 0.1f, 0.12f}, 2.0f);
  // Lifted half a millimetre, so that the table does not hide the contour printed on it.
  std::vector<Polyline> lifted = edges_world;
  for (Polyline& line : lifted) {
    for (Vector3& p_world : line) p_world.z() += 0.0005;
  }
  addPolylines(*lines, lifted);
  lines->addChild(makeCameraFrustums(rig, T_world_left, 0.35).get());
  scenery->addChild(lines.get());
  // A solid's true surface, pale and faint: the fitted shape is drawn over it.
  if (!surface_world.triangles.empty())
    scenery->addChild(makeSurface(surface_world, {0.8f, 0.8f, 0.78f}, 0.8f).get());
  return scenery;
}

}  // namespace hx::inventor
