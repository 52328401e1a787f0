// SPDX-License-Identifier: MIT
#include "inventor/hand_in_world.h"

#include "core/units.h"
#include "inventor/band_graph.h"
#include "inventor/sb_convert.h"

namespace hx::inventor {

namespace {

// Above the table's near edge, tilted 30 degrees so that the index finger points at it.
Transform3 restingT_world_wrist() {
  return makeTransform(Quaternion(Eigen::AngleAxisd(degToRad(30), Vector3::UnitY())),
                       Vector3(-0.12, 0.0, 0.16));
}

}  // namespace

HandInWorld::HandInWorld(LoadedHand hand, const vision::BandSpec& band, const Transform3& T_band_wrist)
    : hand_(std::move(hand)),
      poser_(hand_.graph.get(), hand_.model),
      layer_(makeNode<SoSwitch>()),
      T_world_wrist_(makeNode<SoTransform>()) {
  auto placed = makeNode<SoSeparator>();
  placed->setName("hand_in_world");
  T_world_wrist_->setName("T_world_wrist");
  placed->addChild(T_world_wrist_.get());
  placed->addChild(hand_.graph.get());
  auto on_forearm = makeNode<SoSeparator>();
  auto T_wrist_band = makeNode<SoTransform>();
  T_wrist_band->setName("T_wrist_band");
  setTransform(*T_wrist_band, T_band_wrist.inverse());
  on_forearm->addChild(T_wrist_band.get());
  on_forearm->addChild(makeBandGraph(band).get());
  placed->addChild(on_forearm.get());
  layer_->setName("hand_layer");
  layer_->addChild(placed.get());
  layer_->whichChild = 0;
  setPose(restingT_world_wrist(), hand_.model.configuration(hand_.rest_pose));
}

void HandInWorld::setPose(const Transform3& T_world_wrist, const hand::JointVector& theta) {
  setTransform(*T_world_wrist_, T_world_wrist);
  if (theta.size() == hand_.model.dof()) poser_.setJointAngles(theta);
}

void HandInWorld::setVisible(bool visible) { layer_->whichChild = visible ? 0 : SO_SWITCH_NONE; }

}  // namespace hx::inventor
