// SPDX-License-Identifier: MIT
// Videos and live captures through the frame sources: videos written with OpenCV's
// VideoWriter give back their frames, their count and their times, and track exactly as the
// same frames as images; a live GStreamer test source stands in for cameras.
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>

#include "sim/stereo_renderer.h"
#include "support/temporary_directory.h"
#include "vision/band_tracker.h"
#include "vision/frame_source.h"
#include "vision_test_support.h"

namespace hx::vision {
namespace {

using testing::shippedBand;
using testing::testRig;

template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& error) {
    return error.what();
  }
  return "(no error)";
}

// The same rendered frames as FFV1 videos (lossless) and as PNG images.
struct Recording {
  hx::testing::TemporaryDirectory folder;
  std::string left_video, right_video, left_images, right_images;
};

void writeRecording(Recording& recording, int frames, double fps) {
  sim::StereoRenderer renderer(shippedBand(), testRig(), {});
  const auto poses = sim::explorationTrajectory(frames, fps, 5);
  recording.left_video = (recording.folder / "left.avi").string();
  recording.right_video = (recording.folder / "right.avi").string();
  recording.left_images = (recording.folder / "L_%04d.png").string();
  recording.right_images = (recording.folder / "R_%04d.png").string();
  const cv::Size size(testRig().left.width, testRig().left.height);
  const int ffv1 = cv::VideoWriter::fourcc('F', 'F', 'V', '1');
  cv::VideoWriter left(recording.left_video, cv::CAP_FFMPEG, ffv1, fps, size);
  cv::VideoWriter right(recording.right_video, cv::CAP_FFMPEG, ffv1, fps, size);
  ASSERT_TRUE(left.isOpened() && right.isOpened()) << "OpenCV's FFmpeg backend writes FFV1";
  for (int i = 0; i < frames; ++i) {
    const StereoFrame frame =
        renderer.render(Timestamp::fromSeconds(i / fps), i, poses[static_cast<std::size_t>(i)]);
    left.write(frame.left);
    right.write(frame.right);
    char name[32];
    std::snprintf(name, sizeof name, "L_%04d.png", i);
    cv::imwrite((recording.folder / name).string(), frame.left);
    std::snprintf(name, sizeof name, "R_%04d.png", i);
    cv::imwrite((recording.folder / name).string(), frame.right);
  }
}

TEST(VideoSource, AVideoGivesBackItsFramesCountAndTimesAndTracksAsTheSameImages) {
  Recording recording;
  constexpr int kFrames = 24;
  constexpr double kFps = 25.0;
  writeRecording(recording, kFrames, kFps);
  auto video = openVideoPair(recording.left_video, recording.right_video);
  auto images = openImageSequence(recording.left_images, recording.right_images, kFps);
  EXPECT_EQ(video->size(), kFrames);
  EXPECT_EQ(video->imageSize(), cv::Size(testRig().left.width, testRig().left.height));
  BandTracker from_video(shippedBand(), testRig()), from_images(shippedBand(), testRig());
  int frames = 0, tracked = 0;
  while (auto frame = video->next()) {
    const auto image = images->next();
    ASSERT_TRUE(image);
    EXPECT_EQ(frame->index, image->index);
    EXPECT_NEAR(frame->time.seconds(), frame->index / kFps, 1e-9);
    EXPECT_EQ(cv::norm(frame->left, image->left, cv::NORM_INF), 0.0)
        << "FFV1 is lossless, frame " << frame->index;
    EXPECT_EQ(cv::norm(frame->right, image->right, cv::NORM_INF), 0.0) << frame->index;
    const TrackResult a = from_video.track(*frame), b = from_images.track(*image);
    EXPECT_EQ(a.status, b.status) << frame->index;
    ASSERT_EQ(a.T_left_band.has_value(), b.T_left_band.has_value()) << frame->index;
    if (a.T_left_band) {
      EXPECT_EQ(a.T_left_band->matrix(), b.T_left_band->matrix())
          << "tracked identically, frame " << frame->index;
      ++tracked;
    }
    ++frames;
  }
  EXPECT_EQ(frames, kFrames);
  EXPECT_GT(tracked, kFrames / 2);
  EXPECT_TRUE(video->finished());
  EXPECT_EQ(video->counters().dropped, 0);
}

TEST(VideoSource, AVideoWithoutFramesOrOfAnotherSizeIsNamed) {
  const hx::testing::TemporaryDirectory folder;
  const int ffv1 = cv::VideoWriter::fourcc('F', 'F', 'V', '1');
  const std::string empty = (folder / "empty.avi").string(), small = (folder / "small.avi").string(),
                    large = (folder / "large.avi").string();
  cv::VideoWriter(empty, cv::CAP_FFMPEG, ffv1, 30.0, cv::Size(64, 48)).release();
  for (const auto& [file, size] : {std::pair{small, cv::Size(64, 48)}, std::pair{large, cv::Size(96, 64)}}) {
    cv::VideoWriter writer(file, cv::CAP_FFMPEG, ffv1, 30.0, size);
    for (int i = 0; i < 3; ++i) writer.write(cv::Mat(size, CV_8UC3, cv::Scalar(40, 80, 120)));
  }
  const std::string no_frames = errorOf([&] { openVideoPair(empty, small); });
  EXPECT_NE(no_frames.find("the video " + empty + " has no frames"), std::string::npos) << no_frames;
  const std::string sizes = errorOf([&] { openVideoPair(small, large); });
  EXPECT_NE(sizes.find("small.avi is 64 x 48"), std::string::npos) << sizes;
  EXPECT_NE(sizes.find("large.avi is 96 x 64"), std::string::npos) << sizes;
  EXPECT_NE(errorOf([&] { openVideoPair((folder / "none.avi").string(), small); }).find("none.avi"),
            std::string::npos);
}

TEST(LiveCapture, AGStreamerTestSourceRunsThroughTheLivePath) {
  const std::string pipeline =
      "videotestsrc num-buffers=12 is-live=true ! video/x-raw,width=320,height=240,framerate=30/1 ! "
      "videoconvert ! video/x-raw,format=BGR ! appsink";
  std::unique_ptr<StereoSource> live;
  try {
    live = openCapturePair(pipeline, pipeline);
  } catch (const std::runtime_error& error) {
    GTEST_SKIP() << "no live capture without hardware here (" << error.what()
                 << "): it needs OpenCV with GStreamer and gstreamer1.0-plugins-base (videotestsrc)";
  }
  live->restartClock();
  EXPECT_EQ(live->imageSize(), cv::Size(320, 240));
  std::vector<StereoFrame> frames;
  for (int attempt = 0; attempt < 40 && frames.size() < 10; ++attempt) {
    if (auto frame = live->next()) frames.push_back(std::move(*frame));
  }
  ASSERT_GE(frames.size(), 10u) << live->counters().dropped << " pairs dropped";
  for (std::size_t i = 1; i < frames.size(); ++i) {
    EXPECT_GT(frames[i].time, frames[i - 1].time) << "live frames are stamped as they arrive";
    EXPECT_GT(frames[i].index, frames[i - 1].index);
  }
  for (const StereoFrame& frame : frames) {
    EXPECT_EQ(frame.left.size(), cv::Size(320, 240));
    EXPECT_EQ(frame.left.type(), CV_8UC3);
    ASSERT_TRUE(frame.grab_skew_s);
    EXPECT_GE(*frame.grab_skew_s, 0.0);
  }
  EXPECT_FALSE(live->finished()) << "a live source is never finished by itself";
}

}  // namespace
}  // namespace hx::vision
