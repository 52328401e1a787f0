// SPDX-License-Identifier: MIT
#include "inventor/cloud_graph.h"

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoFaceSet.h>
#include <Inventor/nodes/SoIndexedLineSet.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoMaterialBinding.h>
#include <Inventor/nodes/SoPointSet.h>
#include <Inventor/nodes/SoShapeHints.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/nodes/SoText2.h>
#include <Inventor/nodes/SoTranslation.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "inventor/sb_convert.h"
#include "inventor/unlit_lines.h"

namespace hx::inventor {

PlaneShape planeOver(const std::vector<Vector3>& points_world, const Vector3& centroid, const Vector3& normal,
                     double margin_m, std::string label) {
  PlaneShape plane;
  plane.centroid = centroid;
  // The plane's own axes: u along world x as far as the normal allows.
  Vector3 u = Vector3::UnitX() - Vector3::UnitX().dot(normal) * normal;
  if (u.norm() < 1e-6) u = Vector3::UnitY() - Vector3::UnitY().dot(normal) * normal;
  plane.u = u.normalized();
  plane.v = normal.cross(plane.u).normalized();
  double min_u = 0.0, max_u = 0.0, min_v = 0.0, max_v = 0.0;
  for (const Vector3& p : points_world) {
    const double a = (p - centroid).dot(plane.u), b = (p - centroid).dot(plane.v);
    min_u = std::min(min_u, a);
    max_u = std::max(max_u, a);
    min_v = std::min(min_v, b);
    max_v = std::max(max_v, b);
  }
  // Centred on the points' extent, not on their centroid.
  plane.centroid += 0.5 * (min_u + max_u) * plane.u + 0.5 * (min_v + max_v) * plane.v;
  plane.half_u = 0.5 * (max_u - min_u) + margin_m;
  plane.half_v = 0.5 * (max_v - min_v) + margin_m;
  plane.label = std::move(label);
  return plane;
}

CloudGraph::CloudGraph() : root_(makeNode<SoSeparator>()) {
  root_->setName("contact_cloud");
  auto* points = new SoSeparator;
  points->setName("contact_points");
  auto* unlit = new SoLightModel;
  unlit->model = SoLightModel::BASE_COLOR;
  points->addChild(unlit);
  auto* style = new SoDrawStyle;
  style->pointSize = 4.0f;
  points->addChild(style);
  auto* binding = new SoMaterialBinding;
  binding->value = SoMaterialBinding::PER_VERTEX;
  points->addChild(binding);
  colours_ = new SoMaterial;
  colours_->diffuseColor.setNum(0);
  points->addChild(colours_);
  coordinates_ = new SoCoordinate3;
  coordinates_->point.setNum(0);
  points->addChild(coordinates_);
  points_ = new SoPointSet;
  points_->numPoints = 0;
  points->addChild(points_);
  points_switch_ = new SoSwitch;
  points_switch_->whichChild = 0;
  points_switch_->addChild(points);
  root_->addChild(points_switch_);

  plane_switch_ = new SoSwitch;
  plane_switch_->setName("fitted_plane");
  plane_switch_->whichChild = SO_SWITCH_NONE;
  auto* plane = new SoSeparator;
  auto* two_sided = new SoShapeHints;
  two_sided->vertexOrdering = SoShapeHints::UNKNOWN_ORDERING;  // lit from both sides
  plane->addChild(two_sided);
  auto* material = new SoMaterial;
  material->diffuseColor.setValue(0.35f, 0.55f, 0.95f);
  material->transparency = 0.65f;
  plane->addChild(material);
  plane_corners_ = new SoCoordinate3;
  plane->addChild(plane_corners_);
  auto* face = new SoFaceSet;
  face->numVertices.setValue(4);
  plane->addChild(face);
  auto* text_colour = new SoBaseColor;
  text_colour->rgb.setValue(0.85f, 0.92f, 1.0f);
  plane->addChild(text_colour);
  label_position_ = new SoTranslation;
  plane->addChild(label_position_);
  label_ = new SoText2;
  plane->addChild(label_);
  plane_switch_->addChild(plane);
  root_->addChild(plane_switch_);

  box_switch_ = new SoSwitch;
  box_switch_->setName("fitted_box");
  box_switch_->whichChild = SO_SWITCH_NONE;
  NodeRef<SoSeparator> box = makeUnlitGroup({0.35f, 0.7f, 1.0f}, 2.0f);
  box_corners_ = new SoCoordinate3;
  box->addChild(box_corners_);
  auto* edges = new SoIndexedLineSet;
  // Corners 0-3 on the table, 4-7 above them; bottom, top, then the uprights.
  const int32_t indices[] = {0, 1, 2, 3, 0, -1, 4, 5, 6, 7, 4, -1, 0, 4, -1, 1, 5, -1, 2, 6, -1, 3, 7, -1};
  edges->coordIndex.setValues(0, static_cast<int>(std::size(indices)), indices);
  box->addChild(edges);
  box_switch_->addChild(box.get());
  root_->addChild(box_switch_);
}

void CloudGraph::showBox(const std::optional<BoxShape>& box) {
  if (!box) {
    box_switch_->whichChild = SO_SWITCH_NONE;
    return;
  }
  const Vector3 along(std::cos(box->yaw_rad), std::sin(box->yaw_rad), 0.0);
  const Vector3 across(-along.y(), along.x(), 0.0);
  const double a = 0.5 * box->edges_m.x(), b = 0.5 * box->edges_m.y();
  const Vector3 footprint[] = {box->centre - a * along - b * across, box->centre + a * along - b * across,
                               box->centre + a * along + b * across, box->centre - a * along + b * across};
  for (int i = 0; i < 4; ++i) {
    box_corners_->point.set1Value(i, toSb(footprint[i]));
    box_corners_->point.set1Value(i + 4, toSb(footprint[i] + Vector3(0.0, 0.0, box->edges_m.z())));
  }
  box_switch_->whichChild = 0;
}

bool CloudGraph::boxShown() const { return box_switch_->whichChild.getValue() == 0; }

void CloudGraph::append(const std::vector<Vector3>& p_world, const std::vector<Rgb>& colours) {
  HX_ASSERT(p_world.size() == colours.size(), "one colour per point");
  if (p_world.empty()) return;
  const int first = static_cast<int>(size_);
  const int count = static_cast<int>(size_ + p_world.size());
  if (static_cast<std::size_t>(count) > capacity_) {
    // Coin's fields copy every value when they grow: grow them by doubling, and draw only the
    // points set (numPoints), so that a frame's few points cost what they are.
    capacity_ = std::max<std::size_t>({static_cast<std::size_t>(count), 2 * capacity_, 1024});
    coordinates_->point.setNum(static_cast<int>(capacity_));
    colours_->diffuseColor.setNum(static_cast<int>(capacity_));
  }
  SbVec3f* points = coordinates_->point.startEditing();
  SbColor* rgb = colours_->diffuseColor.startEditing();
  for (std::size_t i = 0; i < p_world.size(); ++i) {
    points[first + static_cast<int>(i)] = toSb(p_world[i]);
    rgb[first + static_cast<int>(i)].setValue(colours[i].x(), colours[i].y(), colours[i].z());
  }
  coordinates_->point.finishEditing();
  colours_->diffuseColor.finishEditing();
  size_ = static_cast<std::size_t>(count);
  points_->numPoints = count;
}

void CloudGraph::reset(const std::vector<Vector3>& p_world, const std::vector<Rgb>& colours) {
  size_ = 0;  // the fields keep their capacity
  points_->numPoints = 0;
  append(p_world, colours);
}

void CloudGraph::recolour(const std::vector<Rgb>& colours) {
  if (colours.size() != size_) {
    throwInvalidArgument("hx::inventor::CloudGraph::recolour()",
                         expectedGot(std::to_string(size_) + " colours", std::to_string(colours.size())));
  }
  if (colours.empty()) return;
  SbColor* rgb = colours_->diffuseColor.startEditing();
  for (std::size_t i = 0; i < colours.size(); ++i)
    rgb[i].setValue(colours[i].x(), colours[i].y(), colours[i].z());
  colours_->diffuseColor.finishEditing();
}

void CloudGraph::showPlane(const std::optional<PlaneShape>& plane) {
  plane_set_ = plane.has_value();
  if (!plane) {
    plane_switch_->whichChild = SO_SWITCH_NONE;
    return;
  }
  const Vector3 corners[] = {plane->centroid - plane->half_u * plane->u - plane->half_v * plane->v,
                             plane->centroid + plane->half_u * plane->u - plane->half_v * plane->v,
                             plane->centroid + plane->half_u * plane->u + plane->half_v * plane->v,
                             plane->centroid - plane->half_u * plane->u + plane->half_v * plane->v};
  for (int i = 0; i < 4; ++i) plane_corners_->point.set1Value(i, toSb(corners[i]));
  label_position_->translation = toSb(corners[2]);
  label_->string = plane->label.c_str();
  plane_switch_->whichChild = plane_visible_ ? 0 : SO_SWITCH_NONE;
}

bool CloudGraph::planeShown() const { return plane_switch_->whichChild.getValue() == 0; }

void CloudGraph::setPointsVisible(bool visible) { points_switch_->whichChild = visible ? 0 : SO_SWITCH_NONE; }

void CloudGraph::setPlaneVisible(bool visible) {
  plane_visible_ = visible;
  plane_switch_->whichChild = plane_visible_ && plane_set_ ? 0 : SO_SWITCH_NONE;
}

std::vector<std::size_t> pointsInRegion(const SbViewVolume& view, const std::vector<Vector3>& p_world,
                                        const SbBox2f& region) {
  std::vector<std::size_t> inside;
  const SbVec3f eye = view.getProjectionPoint();
  const SbVec3f forward = view.getProjectionDirection();
  for (std::size_t i = 0; i < p_world.size(); ++i) {
    const SbVec3f p = toSb(p_world[i]);
    if ((p - eye).dot(forward) <= 0.0f) continue;  // behind the camera
    SbVec3f screen;
    view.projectToScreen(p, screen);
    if (region.intersect(SbVec2f(screen[0], screen[1]))) inside.push_back(i);
  }
  return inside;
}

std::optional<std::size_t> pointNear(const SbViewVolume& view, const std::vector<Vector3>& p_world,
                                     const SbVec2f& at, float radius, float aspect) {
  std::optional<std::size_t> nearest;
  float best = radius * radius;
  float best_depth = std::numeric_limits<float>::infinity();
  const SbVec3f eye = view.getProjectionPoint();
  const SbVec3f forward = view.getProjectionDirection();
  for (std::size_t i = 0; i < p_world.size(); ++i) {
    const SbVec3f p = toSb(p_world[i]);
    const float depth = (p - eye).dot(forward);
    if (depth <= 0.0f) continue;
    SbVec3f screen;
    view.projectToScreen(p, screen);
    const float dx = (screen[0] - at[0]) * aspect, dy = screen[1] - at[1];
    const float distance2 = dx * dx + dy * dy;
    // Among points under the cursor, the one in front.
    if (distance2 < best ||
        (distance2 <= radius * radius && std::abs(distance2 - best) < 1e-8f && depth < best_depth)) {
      best = distance2;
      best_depth = depth;
      nearest = i;
    }
  }
  return nearest;
}

}  // namespace hx::inventor
