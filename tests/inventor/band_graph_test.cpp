// SPDX-License-Identifier: MIT
#include "inventor/band_graph.h"

#include <Inventor/SbViewportRegion.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "hand/human_hand.h"
#include "inventor/coin.h"

namespace hx::inventor {
namespace {

TEST(BandGraph, SpansTheBandsWidthAndRadiusAndRoundTripsThroughAFile) {
  const vision::BandSpec spec =
      vision::readBandSpec(std::filesystem::path(HX_SOURCE_DIR) / "models/wristband/band.yaml");
  const auto band = makeBandGraph(spec);
  SoGetBoundingBoxAction bounds(SbViewportRegion(640, 480));
  bounds.apply(band.get());
  const SbBox3f box = bounds.getBoundingBox();
  EXPECT_NEAR(box.getMax()[0] - box.getMin()[0], 0.044, 1e-4);
  EXPECT_NEAR(box.getMax()[1], 0.040, 1e-3);
  EXPECT_NEAR(box.getMin()[2], -0.040, 1e-3);
  const auto back = readInventorText(toInventorText(band.get()), "band.iv");
  EXPECT_EQ(back->getNumChildren(), 14);  // the band and its 13 markers
}

TEST(BandToWrist, PutsTheBandOnTheForearmWithGreenBetweenTheBackAndTheThumb) {
  const Transform3 T_wrist_band = hand::defaultT_band_wrist().inverse();
  EXPECT_LT(T_wrist_band.translation().x(), 0.0) << "proximal of the wrist";
  const Vector3 green = T_wrist_band.linear() * Vector3::UnitY();
  EXPECT_GT(green.z(), 0.5) << "green marker towards the back of the wrist";
  EXPECT_GT(green.y(), 0.5) << "and towards the thumb";
  EXPECT_TRUE((T_wrist_band.linear() * Vector3::UnitX()).isApprox(Vector3::UnitX()))
      << "axis towards the hand";
}

}  // namespace
}  // namespace hx::inventor
