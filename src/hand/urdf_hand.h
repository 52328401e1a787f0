// SPDX-License-Identifier: MIT
/// @file Hand models as URDF, the robot description that ROS, MoveIt and robot simulators read:
/// any HandModel written as URDF, and a URDF hand read into a HandModel with urdfdom.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hand/hand_model.h"

namespace hx::hand {

/// The model as URDF text: a link per frame, and a joint per frame below the root, revolute
/// with its axis, limits and mimic rule for a joint frame and fixed otherwise. Joints keep their names;
/// a fixed frame's joint is named after its link. The fingertip links are named in a comment.
std::string handModelUrdf(const HandModel& model, const std::string& robot_name);

/// A link's visual geometry, as a URDF `<visual>` gives it, in the link's frame.
struct UrdfVisual {
  enum class Shape { kBox, kCylinder, kSphere, kMesh };
  int frame = -1;  ///< the link's frame in the model
  Transform3 T_link_visual = Transform3::Identity();
  Shape shape = Shape::kBox;
  /// A box's sides; a cylinder's radius, radius and length (along z); a sphere's radius, thrice.
  Vector3 size_m = Vector3::Zero();
  std::string mesh_uri;             ///< a mesh as the URDF names it (package://, file:// or a path)
  std::filesystem::path mesh_file;  ///< where that is on this machine (it may not exist)
  Vector3 mesh_scale = Vector3::Ones();
  std::optional<Vector3> rgb;  ///< the material's colour, 0..1, when it has one
};

/// A URDF hand: its kinematic model, and what to draw of each link.
struct UrdfHand {
  HandModel model;
  std::vector<UrdfVisual> visuals;
};

/// Reads a URDF hand: its revolute, continuous and fixed joints become the model's frames,
/// parents before children, joints in that order; a mimic joint follows its joint. `tip_links` names the
/// fingertip links, thumb first; an empty name is a finger the hand does not have. The configurations are
/// "flat" (every joint at 0, clamped to its limits) and "fist" (every joint at its upper limit). Mesh files
/// are found as mesh_file says (urdfMeshPath()).
/// @throws FileError naming the file for what urdfdom cannot parse (with urdfdom's reason, and
///   the line of the link or joint it names), a prismatic, planar or floating joint, a mimic of
///   no other revolute joint, or a fingertip link that is not there;
///   std::invalid_argument for a mimic of a mimic joint (HandModel).
UrdfHand loadUrdfHand(const std::filesystem::path& file,
                      const std::array<std::string, kFingerCount>& tip_links);

/// The kinematic model alone of loadUrdfHand().
HandModel readUrdfHand(const std::filesystem::path& file,
                       const std::array<std::string, kFingerCount>& tip_links);

/// Where a URDF's mesh URI is on this machine: `file://PATH` is PATH; `package://PKG/REST` is
/// REST below the nearest folder named PKG above the URDF (as a ROS package holds its `urdf/`
/// and `meshes/` folders), else below the URDF's own folder; a relative path is relative to the
/// URDF's folder.
std::filesystem::path urdfMeshPath(const std::string& uri, const std::filesystem::path& urdf_file);

/// The fingertip links of a URDF hand from its sidecar, `<stem>.tips.yaml` beside it:
/// `fingertips: {thumb: LINK, index: LINK, middle: LINK, ring: LINK, little: LINK}`, without
/// the fingers the hand does not have.
std::filesystem::path tipsSidecarPathFor(const std::filesystem::path& urdf_file);
/// The sidecar's text for `model`'s fingertip frames.
std::string urdfTipsText(const HandModel& model);
/// The links by Finger, empty for a finger left out.
/// @throws FileError naming the file, the line and what was expected.
std::array<std::string, kFingerCount> readUrdfTips(const std::filesystem::path& sidecar);
/// The fingertip links of `--tips LINK,LINK,LINK,LINK,LINK`, thumb first; a finger the hand does
/// not have is left empty (`LINK,LINK,LINK,LINK,` has no little finger).
/// @throws std::invalid_argument naming what is wrong, when there are not five fields or all are empty.
std::array<std::string, kFingerCount> parseTipList(const std::string& comma_separated);
/// The fingertip links of `urdf_file`: from `tips` (as parseTipList() takes them) when given,
/// else from its sidecar. @throws FileError naming the URDF when neither names them, saying how to.
std::array<std::string, kFingerCount> fingertipLinksOf(const std::filesystem::path& urdf_file,
                                                       const std::string& tips);

}  // namespace hx::hand
