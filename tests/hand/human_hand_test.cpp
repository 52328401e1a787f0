// SPDX-License-Identifier: MIT
#include "hand/human_hand.h"

#include <gtest/gtest.h>

#include <set>

#include "core/units.h"
#include "hand/kinematics.h"

namespace hx::hand {
namespace {

TEST(HumanHand, HasTheTwentySixDofsOfThePaper) {
  const HumanHand hand = makeHumanHand();
  ASSERT_EQ(hand.model.dof(), 26);
  auto count = [&](const std::string& prefix) {
    int n = 0;
    for (const Joint& joint : hand.model.joints()) n += joint.name.rfind(prefix, 0) == 0 ? 1 : 0;
    return n;
  };
  for (const char* finger : {"index_", "middle_", "ring_", "little_"}) {
    EXPECT_EQ(count(std::string(finger) + "mcp_"), 2) << finger;
    EXPECT_EQ(count(std::string(finger) + "pip"), 1) << finger;
    EXPECT_EQ(count(std::string(finger) + "dip"), 1) << finger;
  }
  EXPECT_EQ(count("thumb_cmc_"), 3);
  EXPECT_EQ(count("thumb_mcp_"), 2);
  EXPECT_EQ(count("thumb_ip"), 1);
  EXPECT_EQ(count("ring_cmc"), 1);
  EXPECT_EQ(count("little_cmc"), 1);
  EXPECT_EQ(count("wrist_"), 2);
}

TEST(HumanHand, TheFlatIndexTipLiesAboutAHandLengthFromTheWrist) {
  const HandDimensions dimensions{0.19, 0.085};
  const HumanHand hand = makeHumanHand(dimensions);
  const auto tips = fingertipPoses(hand.model, hand.model.configuration("flat"));
  const double index = tips[static_cast<int>(Finger::kIndex)].translation().norm();
  const double middle = tips[static_cast<int>(Finger::kMiddle)].translation().x();
  EXPECT_NEAR(index / dimensions.length_m, 0.93, 0.07);
  // The middle fingertip (its end, not the pad sensor) is the hand length away by definition.
  EXPECT_LT(middle, dimensions.length_m);
  EXPECT_GT(middle, 0.9 * dimensions.length_m);
  // Digits in anatomical order from radial (+y) to ulnar (-y).
  for (int f = 1; f + 1 < kFingerCount; ++f)
    EXPECT_GT(tips[f].translation().y(), tips[f + 1].translation().y());
  EXPECT_GT(tips[0].translation().y(), tips[1].translation().y()) << "the thumb is on the radial side";
}

TEST(HumanHand, TheFistTipsLieNearThePalm) {
  const HumanHand hand = makeHumanHand();
  const auto tips = fingertipPoses(hand.model, hand.model.configuration("fist"));
  const PalmShape& palm = hand.palm;
  const Vector3 palm_centre = 0.5 * (palm.min_m + palm.max_m);
  for (Finger finger : {Finger::kIndex, Finger::kMiddle, Finger::kRing, Finger::kLittle}) {
    const Vector3 p = tips[static_cast<int>(finger)].translation();
    // Below the palm's volar face and within its length: curled into the palm.
    EXPECT_LT(p.z(), palm.min_m.z() + 0.01) << fingerName(finger) << " at " << p.transpose();
    EXPECT_GT(p.x(), palm.min_m.x()) << fingerName(finger) << " at " << p.transpose();
    EXPECT_LT(p.x(), palm.max_m.x()) << fingerName(finger) << " at " << p.transpose();
    EXPECT_LT((p - palm_centre).norm(), 0.08) << fingerName(finger) << " at " << p.transpose();
  }
  const Vector3 thumb = tips[static_cast<int>(Finger::kThumb)].translation();
  EXPECT_LT((thumb - palm_centre).norm(), 0.09) << thumb.transpose();
}

TEST(HumanHand, ScalesWithHandLength) {
  const HumanHand small = makeHumanHand({0.16, 0.072});
  const HumanHand large = makeHumanHand({0.20, 0.090});
  const auto small_tips = fingertipPoses(small.model, small.model.configuration("flat"));
  const auto large_tips = fingertipPoses(large.model, large.model.configuration("flat"));
  for (int f = 0; f < kFingerCount; ++f) {
    EXPECT_NEAR(large_tips[f].translation().norm() / small_tips[f].translation().norm(), 0.20 / 0.16, 0.01);
  }
}

TEST(HumanHand, RejectsDimensionsOfNoAdultHand) {
  EXPECT_THROW(makeHumanHand({0.05, 0.02}), std::invalid_argument);
  EXPECT_THROW(makeHumanHand({0.19, 0.19}), std::invalid_argument);
  try {
    makeHumanHand({0.19, std::nan("")});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hx::hand::makeHumanHand(): expected a hand length"),
              std::string::npos);
  }
}

TEST(HumanHand, FlatAndFistRespectTheJointLimits) {
  const HumanHand hand = makeHumanHand();
  for (const char* name : {"flat", "fist"}) {
    const JointVector& theta = hand.model.configuration(name);
    EXPECT_TRUE(hand.model.clampToLimits(theta).isApprox(theta)) << name;
  }
}

}  // namespace
}  // namespace hx::hand
