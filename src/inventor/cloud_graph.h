// SPDX-License-Identifier: MIT
/// @file The contact points and their fitted plane as an Inventor graph, for display.
///
/// Points are appended in place (only the new ones are written, into fields that grow by
/// doubling), so the view stays smooth as a session grows to 100k points; a deletion rebuilds. Each point has
/// its own colour, and the fitted plane is a semi-transparent rectangle over the points' extent with its
/// sigma beside it.
#pragma once

#include <Eigen/Core>
#include <Inventor/SbBox2f.h>
#include <Inventor/SbViewVolume.h>
#include <Inventor/nodes/SoSeparator.h>

#include <optional>
#include <string>
#include <vector>

#include "core/transform.h"
#include "inventor/node_ref.h"

class SoCoordinate3;
class SoTranslation;
class SoMaterial;
class SoPointSet;
class SoSwitch;
class SoText2;

namespace hx::inventor {

using Rgb = Eigen::Vector3f;

/// A plane to show: through `centroid`, spanned by the unit axes `u` and `v`, over
/// [-half_u, half_u] x [-half_v, half_v].
struct PlaneShape {
  Vector3 centroid = Vector3::Zero();
  Vector3 u = Vector3::UnitX(), v = Vector3::UnitY();
  double half_u = 0.0, half_v = 0.0;
  std::string label;  ///< shown at a corner, e.g. "sigma 4.7 mm"
};

/// An upright box to show: its footprint's centre on the table, yaw about world z, edges.
struct BoxShape {
  Vector3 centre = Vector3::Zero();
  double yaw_rad = 0.0;
  Vector3 edges_m = Vector3::Zero();  ///< along its yaw, across, up
};

/// The plane over the points' extent in the plane's own axes (`normal` unit), with a margin.
PlaneShape planeOver(const std::vector<Vector3>& points_world, const Vector3& centroid, const Vector3& normal,
                     double margin_m, std::string label);

class CloudGraph {
 public:
  CloudGraph();

  SoSeparator* root() const { return root_.get(); }
  std::size_t size() const { return size_; }

  /// Adds points after those shown. O(new points).
  void append(const std::vector<Vector3>& p_world, const std::vector<Rgb>& colours);
  /// Replaces every point.
  void reset(const std::vector<Vector3>& p_world, const std::vector<Rgb>& colours);
  /// New colours for the points shown, one each.
  /// @throws std::invalid_argument for a count other than size().
  void recolour(const std::vector<Rgb>& colours);
  void showPlane(const std::optional<PlaneShape>& plane);
  /// The fitted box's twelve edges, for objects that are not flat.
  void showBox(const std::optional<BoxShape>& box);
  bool boxShown() const;
  bool planeShown() const;
  /// The points and the plane can be hidden each, without losing them.
  void setPointsVisible(bool visible);
  void setPlaneVisible(bool visible);

 private:
  NodeRef<SoSeparator> root_;
  SoCoordinate3* coordinates_ = nullptr;  // the nodes belong to root_
  SoMaterial* colours_ = nullptr;
  SoPointSet* points_ = nullptr;
  SoSwitch* points_switch_ = nullptr;
  SoSwitch* box_switch_ = nullptr;
  SoCoordinate3* box_corners_ = nullptr;
  SoSwitch* plane_switch_ = nullptr;
  bool plane_visible_ = true, plane_set_ = false;
  SoCoordinate3* plane_corners_ = nullptr;
  SoTranslation* label_position_ = nullptr;
  SoText2* label_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;  // values allocated in the fields, >= size_
};

/// The indices of the points whose projection lies in `region` (normalised viewport
/// coordinates, 0..1, y up), in front of the camera.
std::vector<std::size_t> pointsInRegion(const SbViewVolume& view, const std::vector<Vector3>& p_world,
                                        const SbBox2f& region);

/// The point nearest to `at` on screen (normalised, y up) within `radius` (normalised by the
/// viewport's height), or nothing. `aspect` is the viewport's width over its height.
std::optional<std::size_t> pointNear(const SbViewVolume& view, const std::vector<Vector3>& p_world,
                                     const SbVec2f& at, float radius, float aspect);

}  // namespace hx::inventor
