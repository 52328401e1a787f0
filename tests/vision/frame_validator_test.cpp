// SPDX-License-Identifier: MIT
#include "vision/frame_validator.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace hx::vision {
namespace {

StereoFrame frameAt(long long index, double time_s) {
  StereoFrame frame;
  frame.index = index;
  frame.time = Timestamp::fromSeconds(time_s);
  cv::RNG rng(static_cast<std::uint64_t>(index + 1));
  for (cv::Mat* image : {&frame.left, &frame.right}) {
    *image = cv::Mat(480, 640, CV_8UC3);
    rng.fill(*image, cv::RNG::UNIFORM, 20, 200);
  }
  return frame;
}

TEST(FrameValidator, RejectsEachBadFrameWithItsCounterAndCountsGaps) {
  FrameValidator validator(cv::Size(640, 480));
  EXPECT_EQ(validator.validate(frameAt(0, 0.00)), FrameFault::kNone);

  StereoFrame black = frameAt(1, 0.04);
  black.right.setTo(cv::Scalar::all(3));
  EXPECT_EQ(validator.validate(black), FrameFault::kBlack);

  StereoFrame saturated = frameAt(2, 0.08);
  saturated.left.setTo(cv::Scalar::all(255));
  EXPECT_EQ(validator.validate(saturated), FrameFault::kSaturated);

  StereoFrame small = frameAt(3, 0.12);
  small.left = cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(100));
  EXPECT_EQ(validator.validate(small), FrameFault::kWrongSize);

  StereoFrame grey = frameAt(4, 0.16);
  grey.right = cv::Mat(480, 640, CV_8UC1, cv::Scalar(100));
  EXPECT_EQ(validator.validate(grey), FrameFault::kWrongSize) << "8-bit BGR is expected";

  StereoFrame missing = frameAt(5, 0.20);
  missing.left.release();
  EXPECT_EQ(validator.validate(missing), FrameFault::kMissingImage);

  StereoFrame apart = frameAt(6, 0.24);
  apart.grab_skew_s = 0.02;  // the right image grabbed 20 ms after the left
  EXPECT_EQ(validator.validate(apart), FrameFault::kUnsynchronised);
  StereoFrame together = frameAt(7, 0.28);
  together.grab_skew_s = 0.002;
  EXPECT_EQ(validator.validate(together), FrameFault::kNone);

  // Frames 8 and 9 never came.
  EXPECT_EQ(validator.validate(frameAt(10, 0.40)), FrameFault::kNone);
  EXPECT_EQ(validator.validate(frameAt(11, 0.38)), FrameFault::kOutOfOrder) << "earlier than the last frame";
  EXPECT_EQ(validator.validate(frameAt(11, 0.44)), FrameFault::kNone) << "the stream goes on";

  const FrameCounters& counters = validator.counters();
  EXPECT_EQ(counters.frames, 11);
  EXPECT_EQ(counters.accepted, 4);
  EXPECT_EQ(counters.unsynchronised, 1);
  EXPECT_EQ(counters.black, 1);
  EXPECT_EQ(counters.saturated, 1);
  EXPECT_EQ(counters.wrong_size, 2);
  EXPECT_EQ(counters.missing_image, 1);
  EXPECT_EQ(counters.out_of_order, 1);
  EXPECT_EQ(counters.rejected(), 7);
  EXPECT_EQ(counters.dropped, 2);
}

TEST(FrameValidator, ADimButRealSceneIsAccepted) {
  FrameValidator validator(cv::Size(640, 480));
  StereoFrame dim = frameAt(0, 0.0);
  dim.left = dim.left * 0.1;  // mean about 11
  dim.right = dim.right * 0.1;
  EXPECT_EQ(validator.validate(dim), FrameFault::kNone);
  StereoFrame bright = frameAt(1, 0.04);
  bright.left(cv::Rect(0, 0, 640, 200)).setTo(cv::Scalar::all(255));  // a window in view: 42 %
  EXPECT_EQ(validator.validate(bright), FrameFault::kNone);
}

}  // namespace
}  // namespace hx::vision
