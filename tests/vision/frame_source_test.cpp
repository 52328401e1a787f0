// SPDX-License-Identifier: MIT
#include "vision/frame_source.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <regex>

#include "support/temporary_directory.h"
#include "vision/band_template.h"
#include "vision_test_support.h"

namespace hx::vision {
namespace {

TEST(ImageSequence, ReadsPairsFromZeroAndCountsADroppedSide) {
  const hx::testing::TemporaryDirectory folder;
  const cv::Mat image(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
  for (int i = 0; i < 4; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "L_%04d.png", i);
    cv::imwrite((folder / name).string(), image);
    std::snprintf(name, sizeof name, "R_%04d.png", i);
    if (i != 2) cv::imwrite((folder / name).string(), image);  // one right image is missing
  }
  auto source = openImageSequence((folder / "L_%04d.png").string(), (folder / "R_%04d.png").string(), 30.0);
  EXPECT_EQ(source->size(), 4);
  std::vector<long long> indices;
  while (auto frame = source->next()) {
    indices.push_back(frame->index);
    EXPECT_NEAR(frame->time.seconds(), frame->index / 30.0, 1e-9);
  }
  EXPECT_EQ(indices, (std::vector<long long>{0, 1, 3}));
  EXPECT_EQ(source->counters().dropped, 1);
  EXPECT_TRUE(source->finished());
}

TEST(ImageSequence, APatternWithoutOneIntegerIsRejected) {
  EXPECT_THROW(openImageSequence("left.png", "R_%04d.png"), std::invalid_argument);
  EXPECT_THROW(openImageSequence("L_%s.png", "R_%04d.png"), std::invalid_argument);
  EXPECT_THROW(openImageSequence("L_%d_%d.png", "R_%04d.png"), std::invalid_argument);
}

TEST(BandTemplate, IsDrawnAtOneToOneScaleWithEveryMarker) {
  const BandSpec& spec = testing::shippedBand();
  const std::string svg = bandTemplateSvg(spec);
  // The band's length is its circumference plus the glue overlap, in millimetres.
  const double circumference_mm = 2.0 * 3.14159265358979 * 40.0;
  const std::regex band_rect(R"re(<rect x="10.000" y="10.000" width="([0-9.]+)" height="([0-9.]+)")re");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(svg, match, band_rect)) << svg.substr(0, 400);
  EXPECT_NEAR(std::stod(match[1]), circumference_mm + 15.0, 0.01);
  EXPECT_NEAR(std::stod(match[2]), 44.0, 0.01);
  EXPECT_NE(svg.find("mm\" height="), std::string::npos) << "the page is sized in millimetres";
  const auto count = [&](const std::string& fill) {
    std::size_t n = 0;
    for (std::size_t at = svg.find(fill); at != std::string::npos; at = svg.find(fill, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("fill=\"#d81f1f\""), 12u);
  EXPECT_EQ(count("fill=\"#1faa2e\""), 1u);
  EXPECT_NE(svg.find("width=\"50\""), std::string::npos) << "the scale bar";
}

}  // namespace
}  // namespace hx::vision
