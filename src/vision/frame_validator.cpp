// SPDX-License-Identifier: MIT
#include "vision/frame_validator.h"

#include <opencv2/core.hpp>

namespace hx::vision {

const char* frameFaultName(FrameFault fault) {
  switch (fault) {
    case FrameFault::kNone:
      return "none";
    case FrameFault::kMissingImage:
      return "missing image";
    case FrameFault::kWrongSize:
      return "wrong size";
    case FrameFault::kBlack:
      return "black";
    case FrameFault::kSaturated:
      return "saturated";
    case FrameFault::kOutOfOrder:
      return "out of order";
    case FrameFault::kUnsynchronised:
      return "unsynchronised";
  }
  return "unknown";
}

FrameValidator::FrameValidator(cv::Size image_size, FrameValidatorOptions options)
    : image_size_(image_size), options_(options) {}

ImageLevels imageLevels(const cv::Mat& bgr) {
  const cv::Scalar mean = cv::mean(bgr);
  cv::Mat bright;
  cv::inRange(bgr, cv::Scalar(250, 250, 250), cv::Scalar(255, 255, 255), bright);
  return {(mean[0] + mean[1] + mean[2]) / 3.0, cv::countNonZero(bright)};
}

FrameFault FrameValidator::imageFault(const cv::Mat& image, const ImageLevels* kept_levels,
                                      ImageLevels& levels) const {
  if (image.empty()) return FrameFault::kMissingImage;
  if (image.size() != image_size_ || image.type() != CV_8UC3) return FrameFault::kWrongSize;
  // A frame kept as its band region is black elsewhere: its levels are the recorded ones.
  levels = kept_levels ? *kept_levels : imageLevels(image);
  if (levels.mean < options_.black_mean) return FrameFault::kBlack;
  if (static_cast<double>(levels.saturated) >
      options_.saturated_fraction * static_cast<double>(image.total()))
    return FrameFault::kSaturated;
  return FrameFault::kNone;
}

FrameFault FrameValidator::validate(const StereoFrame& frame) {
  ++counters_.frames;
  FrameFault fault = FrameFault::kNone;
  if (last_time_ && frame.time <= *last_time_) {
    fault = FrameFault::kOutOfOrder;
  } else {
    if (last_index_ && frame.index > *last_index_ + 1) counters_.dropped += frame.index - *last_index_ - 1;
    const FrameRead* kept = frame.kept ? &*frame.kept : nullptr;
    fault = imageFault(frame.left, kept ? &kept->left_levels : nullptr, levels_[0]);
    if (fault == FrameFault::kNone)
      fault = imageFault(frame.right, kept ? &kept->right_levels : nullptr, levels_[1]);
    if (fault == FrameFault::kNone && frame.grab_skew_s && *frame.grab_skew_s > options_.max_grab_skew_s) {
      fault = FrameFault::kUnsynchronised;
    }
  }
  switch (fault) {
    case FrameFault::kNone:
      ++counters_.accepted;
      break;
    case FrameFault::kMissingImage:
      ++counters_.missing_image;
      break;
    case FrameFault::kWrongSize:
      ++counters_.wrong_size;
      break;
    case FrameFault::kBlack:
      ++counters_.black;
      break;
    case FrameFault::kSaturated:
      ++counters_.saturated;
      break;
    case FrameFault::kOutOfOrder:
      ++counters_.out_of_order;
      break;
    case FrameFault::kUnsynchronised:
      ++counters_.unsynchronised;
      break;
  }
  if (fault != FrameFault::kOutOfOrder) {
    last_time_ = frame.time;
    last_index_ = frame.index;
  }
  return fault;
}

}  // namespace hx::vision
