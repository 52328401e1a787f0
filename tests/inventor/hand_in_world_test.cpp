// SPDX-License-Identifier: MIT
#include "inventor/hand_in_world.h"

#include <gtest/gtest.h>

#include "core/data_paths.h"
#include "core/units.h"
#include "hand/human_hand.h"
#include "hand/kinematics.h"
#include "support/coin_pose.h"

namespace hx::inventor {
namespace {

using testing::coinPoseOf;

HandInWorld shippedHandInWorld() {
  return HandInWorld(loadHandModel(modelFile("hand/hand.iv")),
                     vision::readBandSpec(modelFile("wristband/band.yaml")), hand::defaultT_band_wrist());
}

TEST(HandInWorld, PlacesTheFingertipsWhereTheKinematicsPutThem) {
  HandInWorld hand = shippedHandInWorld();
  const Transform3 T_world_wrist = makeTransform(
      Quaternion(Eigen::AngleAxisd(0.4, Vector3(1, 2, 3).normalized())), Vector3(0.1, -0.2, 0.3));
  const hand::JointVector theta = hand.model().configuration("fist");
  hand.setPose(T_world_wrist, theta);
  const auto T_wrist_tips = hand::fingertipPoses(hand.model(), theta);
  for (hand::Finger finger : hand::kAllFingers) {
    const std::string& frame = hand.model().frames()[hand.model().fingertipFrame(finger)].name;
    const Transform3 T_world_tip = coinPoseOf(hand.root(), frame);
    EXPECT_LT(
        (T_world_tip.translation() - T_world_wrist * T_wrist_tips[static_cast<int>(finger)].translation())
            .norm(),
        1e-5)
        << frame;
  }
  // The band is strapped where the setup puts it: its frame at T_world_wrist * T_wrist_band.
  const Transform3 T_world_band = coinPoseOf(hand.root(), "T_wrist_band");
  EXPECT_LT(
      (T_world_band.translation() - (T_world_wrist * hand::defaultT_band_wrist().inverse()).translation())
          .norm(),
      1e-5);
}

TEST(HandInWorld, RestsInTheSidecarsRestPoseUntilDriven) {
  HandInWorld hand = shippedHandInWorld();
  const hand::JointVector rest = hand.model().configuration(hand::makeHumanHand().rest_pose);
  const auto T_wrist_tips = hand::fingertipPoses(hand.model(), rest);
  const Transform3 T_world_wrist = coinPoseOf(hand.root(), "T_world_wrist");
  const hand::Finger index = hand::Finger::kIndex;
  const std::string& frame = hand.model().frames()[hand.model().fingertipFrame(index)].name;
  EXPECT_LT((coinPoseOf(hand.root(), frame).translation() -
             T_world_wrist * T_wrist_tips[static_cast<int>(index)].translation())
                .norm(),
            1e-5);
  EXPECT_GT(T_world_wrist.translation().z(), 0.05) << "above the table";
  // A joint vector of the wrong length moves the wrist and leaves the fingers.
  hand.setPose(Transform3::Identity(), hand::JointVector::Zero(3));
  EXPECT_LT(coinPoseOf(hand.root(), "T_world_wrist").translation().norm(), 1e-9);
}

TEST(HandInWorld, HidesAndShowsItsLayer) {
  HandInWorld hand = shippedHandInWorld();
  EXPECT_EQ(hand.root()->whichChild.getValue(), 0);
  hand.setVisible(false);
  EXPECT_EQ(hand.root()->whichChild.getValue(), SO_SWITCH_NONE);
  hand.setVisible(true);
  EXPECT_EQ(hand.root()->whichChild.getValue(), 0);
}

}  // namespace
}  // namespace hx::inventor
