// SPDX-License-Identifier: MIT
/// @file The 26-DoF human hand of the paper, sized from hand length and breadth.
///
/// Segment lengths are the proportions of Buchholz, Armstrong and Goldstein (1992,
/// Ergonomics 35(3)) as fractions of hand length. The placement of the joints across the
/// palm and the display radii are our estimates from hand breadth (docs/hand-model.md).
///
/// Wrist frame (the root): origin at the wrist (distal wrist crease, on the axis of the third
/// metacarpal), x distal along the middle finger, y radial (towards the thumb of a right hand),
/// z = x cross y dorsal. The palm faces -z. Flexion is a positive rotation about the joint's
/// local y axis and curls a finger towards the palm.
#pragma once

#include <string>
#include <vector>

#include "hand/hand_model.h"

namespace hx::hand {

/// External hand measurements, as an anthropometrist takes them.
struct HandDimensions {
  double length_m = 0.190;   ///< distal wrist crease to the tip of the middle finger
  double breadth_m = 0.085;  ///< across the metacarpal heads, index to little finger
};

/// What a display needs to draw one segment: a capsule from a frame's origin along its x.
struct SegmentShape {
  int frame = -1;
  double length_m = 0.0;
  double radius_m = 0.0;
};

/// The palm, drawn as a box in the frame `frame` (min and max corners in that frame).
struct PalmShape {
  int frame = -1;
  Vector3 min_m = Vector3::Zero();
  Vector3 max_m = Vector3::Zero();
};

struct HumanHand {
  HandModel model;
  HandDimensions dimensions;
  std::vector<SegmentShape> segments;
  PalmShape palm;
  /// The configuration the hand is shown in while nothing drives it (the sidecar's rest_pose).
  std::string rest_pose = "point";
};

/// The usual offset of the wrist from the marker band, `T_band_wrist`: the band sits on the
/// forearm with ring A 45 mm proximal of the wrist, its axis along the forearm towards the
/// hand (wrist x) and its green marker between the back of the wrist and its thumb side (45
/// deg from wrist z towards wrist y). A setup (scenario, calibration) may set another.
Transform3 defaultT_band_wrist();

/// The hand of the given size, with its "flat" and "fist" configurations.
/// @throws std::invalid_argument unless 0.10 m <= length <= 0.30 m and
///         0.30 <= breadth / length <= 0.65 (outside any adult hand).
HumanHand makeHumanHand(const HandDimensions& dimensions = {});

}  // namespace hx::hand
