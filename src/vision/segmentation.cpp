// SPDX-License-Identifier: MIT
#include "vision/segmentation.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace hx::vision {

Segmenter::Segmenter(const BandColours& colours) {
  const auto fill = [this](const HsvRange& range, std::uint8_t bit) {
    for (int h = 0; h < 180; ++h) {
      // OpenCV's 8-bit hue is degrees / 2; compare on the circle.
      double difference = std::abs(h * 2.0 - range.hue_deg);
      difference = std::min(difference, 360.0 - difference);
      if (difference <= range.hue_tolerance_deg) hue_[h] |= bit;
    }
    for (int x = 0; x < 256; ++x) {
      if (x >= range.s_min && x <= range.s_max) saturation_[x] |= bit;
      if (x >= range.v_min && x <= range.v_max) value_[x] |= bit;
    }
  };
  fill(colours.yellow, kYellowBit);
  fill(colours.red, kRedBit);
  fill(colours.green, kGreenBit);
}

void Segmenter::segment(const cv::Mat& bgr, cv::Mat& labels, const cv::Rect& roi) const {
  CV_Assert(bgr.type() == CV_8UC3);
  labels.create(bgr.size(), CV_8U);
  const cv::Rect area =
      roi.area() > 0 ? (roi & cv::Rect(0, 0, bgr.cols, bgr.rows)) : cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (area != cv::Rect(0, 0, bgr.cols, bgr.rows)) labels.setTo(0);
  if (area.area() == 0) return;
  cv::Mat hsv;
  cv::cvtColor(bgr(area), hsv, cv::COLOR_BGR2HSV);
  for (int y = 0; y < area.height; ++y) {
    const std::uint8_t* in = hsv.ptr<std::uint8_t>(y);
    std::uint8_t* out = labels.ptr<std::uint8_t>(y + area.y) + area.x;
    for (int x = 0; x < area.width; ++x, in += 3) out[x] = hue_[in[0]] & saturation_[in[1]] & value_[in[2]];
  }
}

cv::Mat Segmenter::mask(const cv::Mat& labels, ColourBit bit) {
  cv::Mat result;
  cv::compare(labels & bit, 0, result, cv::CMP_NE);
  return result;
}

}  // namespace hx::vision
