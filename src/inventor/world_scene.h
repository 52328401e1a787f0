// SPDX-License-Identifier: MIT
/// @file The static part of the 3D view: the table the object stands on and the world axes.
#pragma once

#include <Inventor/nodes/SoCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include "core/transform.h"
#include "core/triangle_mesh.h"
#include "inventor/node_ref.h"
#include "inventor/unlit_lines.h"
#include "vision/stereo_rig.h"

namespace hx::inventor {

struct WorldSceneOptions {
  double table_width_m = 0.8;  ///< along world x
  double table_depth_m = 0.6;  ///< along world y
  double axis_length_m = 0.1;  ///< length of the drawn world axes
};

/// A table top whose upper face is the world plane z = 0, and the world axes
/// (x red, y green, z blue) at the origin. Units are metres.
NodeRef<SoSeparator> makeWorldScene(const WorldSceneOptions& options = {});

/// The stereo rig's two viewing pyramids, out to `depth_m`, placed at `T_world_left` (the
/// right camera from the rig's T_right_left). Lines only, unlit.
NodeRef<SoSeparator> makeCameraFrustums(const vision::StereoRig& rig, const Transform3& T_world_left,
                                        double depth_m);

/// What a session shows of its setting: the touched object's edges or contour (known in
/// simulation; none otherwise) and the cameras' viewing pyramids out to the table.
NodeRef<SoSeparator> makeObjectScenery(const std::vector<Polyline>& edges_world, const vision::StereoRig& rig,
                                       const Transform3& T_world_left,
                                       const TriangleMesh& surface_world = {});

/// Points `camera` at the table from the front right, above it: the view a session starts with.
void lookAtTheTable(SoCamera& camera);
/// The same view, closer: a solid of `surface_world` and the hand around it fill the view.
void lookAtTheObject(SoCamera& camera, const TriangleMesh& surface_world);

/// Three coloured arrows of the given length (metres) along a frame's x, y and z axes.
NodeRef<SoSeparator> makeAxes(double length_m);

}  // namespace hx::inventor
