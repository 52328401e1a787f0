// SPDX-License-Identifier: MIT
// The camera views: the tracker's state under the images, and what it says of a replayed
// frame that was recorded as the band's region only.
#include "camera_view.h"

#include <QLabel>
#include <gtest/gtest.h>

#include "core/data_paths.h"
#include "sim/stereo_renderer.h"
#include "support/gui_test_support.h"

namespace hx::gui {
namespace {

TEST(CameraViewTest, AFrameKeptAsTheBandsRegionSaysSoUnderTheImages) {
  REQUIRE_DISPLAY();
  testing::application();
  const vision::BandSpec band = vision::readBandSpec(modelFile("wristband/band.yaml"));
  const vision::StereoRig rig = vision::makeParallelRig();
  sim::StereoRenderer renderer(band, rig);
  vision::StereoFrame frame = renderer.render(Timestamp(), 0, std::nullopt);
  vision::TrackResult lost;
  lost.why_lost = "no green marker";
  CameraView view;
  const auto* state = view.findChild<QLabel*>("tracker_state");
  view.show(frame, band, band.colours, rig, lost);
  EXPECT_TRUE(state->text().contains("no green marker")) << state->text().toStdString();
  EXPECT_FALSE(state->text().contains("region")) << "a whole frame";
  frame.kept = vision::FrameRead{{cv::Rect(100, 100, 80, 60), cv::Rect(90, 100, 80, 60)}, {}, {}};
  view.show(frame, band, band.colours, rig, lost);
  EXPECT_TRUE(state->text().contains("recorded as the band's region only")) << state->text().toStdString();
}

}  // namespace
}  // namespace hx::gui
