// SPDX-License-Identifier: MIT
/// @file The hand in the 3D view: its graph placed at the wrist pose, the wristband where it is
/// strapped on the forearm, in a layer that can be hidden.
#pragma once

#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/nodes/SoTransform.h>

#include "core/transform.h"
#include "inventor/hand_graph.h"
#include "inventor/node_ref.h"
#include "vision/band_spec.h"

namespace hx::inventor {

class HandInWorld {
 public:
  /// `hand` in its rest pose, resting above the table until a session drives it; the band at
  /// `T_band_wrist` from the wrist.
  HandInWorld(LoadedHand hand, const vision::BandSpec& band, const Transform3& T_band_wrist);

  /// The layer to add to a scene: a switch named "hand_layer" over "hand_in_world".
  SoSwitch* root() const { return layer_.get(); }
  const hand::HandModel& model() const { return hand_.model; }

  /// Places the wrist, and poses the fingers when `theta` has one angle per joint of the model.
  void setPose(const Transform3& T_world_wrist, const hand::JointVector& theta);
  void setVisible(bool visible);

 private:
  LoadedHand hand_;
  HandPoser poser_;
  NodeRef<SoSwitch> layer_;
  NodeRef<SoTransform> T_world_wrist_;
};

}  // namespace hx::inventor
