// SPDX-License-Identifier: MIT
#include "vision/frame_source.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <stdexcept>

#include "core/error.h"
#include "vision/image_files.h"

namespace hx::vision {

namespace {

// The left side is looked for first, so that a mistake in both is named where a person reads first.
PairedImages pairedInOrder(const std::string& left, const std::string& right) {
  ImageFiles left_files = findImages(left);
  return pairImages(left_files, findImages(right));
}

// Pairs by number, read in the order of their numbers; a frame's index is its number, and its
// time counts from the first number at `rate_hz`, so a gap is a gap in time too.
class ImageSequence final : public StereoSource {
 public:
  ImageSequence(const std::string& left, const std::string& right, double rate_hz)
      : paired_(pairedInOrder(left, right)),
        description_("images " + left + " and " + right + ": " + paired_.summary),
        period_s_(1.0 / rate_hz) {}
  std::optional<StereoFrame> next() override {
    while (next_ < paired_.pairs.size()) {
      const ImagePair& pair = paired_.pairs[next_++];
      StereoFrame frame;
      frame.index = pair.number;
      frame.time =
          Timestamp::fromSeconds(static_cast<double>(pair.number - paired_.pairs.front().number) * period_s_);
      if (!pair.left.empty()) frame.left = cv::imread(pair.left.string(), cv::IMREAD_COLOR);
      if (!pair.right.empty()) frame.right = cv::imread(pair.right.string(), cv::IMREAD_COLOR);
      if (frame.left.empty() || frame.right.empty() || frame.left.size() != frame.right.size()) {
        ++counters_.dropped;
        continue;
      }
      ++counters_.frames;
      return frame;
    }
    return std::nullopt;
  }
  bool finished() const override { return next_ >= paired_.pairs.size(); }
  std::optional<long long> size() const override { return static_cast<long long>(paired_.pairs.size()); }
  std::string description() const override { return description_; }
  const FrameSourceCounters& counters() const override { return counters_; }

 private:
  PairedImages paired_;
  std::string description_;
  double period_s_;
  std::size_t next_ = 0;
  FrameSourceCounters counters_;
};

// What a capture says its frames are, if it says.
std::optional<cv::Size> sizeOf(const cv::VideoCapture& capture) {
  const auto width = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH));
  const auto height = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT));
  if (width <= 0 || height <= 0) return std::nullopt;
  return cv::Size(width, height);
}

std::string sizeText(const std::optional<cv::Size>& size) {
  return size ? std::to_string(size->width) + " x " + std::to_string(size->height)
              : std::string("of unknown size");
}

class CapturePair final : public StereoSource {
 public:
  CapturePair(const cv::VideoCapture& left, const cv::VideoCapture& right, std::string description, bool live)
      : left_(left), right_(right), description_(std::move(description)), live_(live) {
    const double fps = left_.get(cv::CAP_PROP_FPS);
    period_s_ = fps > 1.0 && fps < 1000.0 ? 1.0 / fps : 1.0 / 30.0;
    if (!live) {
      const double frames = left_.get(cv::CAP_PROP_FRAME_COUNT);
      if (frames > 0) count_ = static_cast<long long>(frames);
    }
  }
  void restartClock() override { clock_.restart(); }
  std::optional<StereoFrame> next() override {
    if (finished_) return std::nullopt;
    StereoFrame frame;
    // Both grabs first, then decoding: the pair is as close in time as the cameras allow.
    const Timestamp before_left = clock_.now();
    bool got_left = left_.grab();
    const Timestamp before_right = clock_.now();
    bool got_right = right_.grab();
    got_left = got_left && left_.retrieve(frame.left);
    got_right = got_right && right_.retrieve(frame.right);
    if (live_) frame.grab_skew_s = std::chrono::duration<double>(before_right - before_left).count();
    if (!got_left && !got_right && !live_) {
      finished_ = true;
      return std::nullopt;
    }
    frame.index = index_++;
    frame.time = live_ ? clock_.now() : Timestamp::fromSeconds(frame.index * period_s_);
    if (!got_left || !got_right || frame.left.size() != frame.right.size()) {
      ++counters_.dropped;
      return std::nullopt;
    }
    ++counters_.frames;
    return frame;
  }
  bool finished() const override { return finished_; }
  std::optional<long long> size() const override { return count_; }
  std::optional<cv::Size> imageSize() const override { return sizeOf(left_); }
  std::string description() const override { return description_; }
  const FrameSourceCounters& counters() const override { return counters_; }

 private:
  cv::VideoCapture left_, right_;
  std::string description_;
  bool live_;
  double period_s_ = 1.0 / 30.0;
  std::optional<long long> count_;
  long long index_ = 0;
  bool finished_ = false;
  SessionClock clock_;
  FrameSourceCounters counters_;
};

class Generated final : public StereoSource {
 public:
  Generated(std::function<StereoFrame(long long)> generate, long long count, std::string description)
      : generate_(std::move(generate)), count_(count), description_(std::move(description)) {}
  std::optional<StereoFrame> next() override {
    if (index_ >= count_) return std::nullopt;
    ++counters_.frames;
    return generate_(index_++);
  }
  bool finished() const override { return index_ >= count_; }
  std::optional<long long> size() const override { return count_; }
  std::string description() const override { return description_; }
  const FrameSourceCounters& counters() const override { return counters_; }

 private:
  std::function<StereoFrame(long long)> generate_;
  long long count_, index_ = 0;
  std::string description_;
  FrameSourceCounters counters_;
};

}  // namespace

std::unique_ptr<StereoSource> openImageSequence(const std::string& left, const std::string& right,
                                                double rate_hz) {
  return std::make_unique<ImageSequence>(left, right, rate_hz);
}

std::unique_ptr<StereoSource> openVideoPair(const std::string& left_file, const std::string& right_file) {
  cv::VideoCapture left(left_file), right(right_file);
  if (!left.isOpened()) throw std::runtime_error("cannot open the video " + left_file);
  if (!right.isOpened()) throw std::runtime_error("cannot open the video " + right_file);
  for (const auto& [capture, file] : {std::pair{&left, &left_file}, std::pair{&right, &right_file}}) {
    if (capture->get(cv::CAP_PROP_FRAME_COUNT) == 0.0 || !sizeOf(*capture))
      throw std::runtime_error("the video " + *file + " has no frames");
  }
  if (sizeOf(left) != sizeOf(right)) {
    throw std::runtime_error("the videos are of two sizes: " + left_file + " is " + sizeText(sizeOf(left)) +
                             ", " + right_file + " is " + sizeText(sizeOf(right)));
  }
  return std::make_unique<CapturePair>(std::move(left), std::move(right),
                                       "videos " + left_file + " and " + right_file, false);
}

std::unique_ptr<StereoSource> openCameraPair(int left_device, int right_device) {
  cv::VideoCapture left(left_device), right(right_device);
  if (!left.isOpened()) throw std::runtime_error("cannot open camera " + std::to_string(left_device));
  if (!right.isOpened()) throw std::runtime_error("cannot open camera " + std::to_string(right_device));
  for (cv::VideoCapture* camera : {&left, &right}) {
    camera->set(cv::CAP_PROP_FRAME_WIDTH, 640);
    camera->set(cv::CAP_PROP_FRAME_HEIGHT, 480);
  }
  return std::make_unique<CapturePair>(
      std::move(left), std::move(right),
      "cameras " + std::to_string(left_device) + " and " + std::to_string(right_device), true);
}

std::unique_ptr<StereoSource> openCapturePair(const std::string& left, const std::string& right) {
  cv::VideoCapture left_capture(left), right_capture(right);
  if (!left_capture.isOpened()) throw std::runtime_error("cannot open the capture " + left);
  if (!right_capture.isOpened()) throw std::runtime_error("cannot open the capture " + right);
  return std::make_unique<CapturePair>(std::move(left_capture), std::move(right_capture),
                                       "captures " + left + " and " + right, true);
}

std::unique_ptr<StereoSource> makeGeneratedSource(std::function<StereoFrame(long long index)> generate,
                                                  long long count, std::string description) {
  return std::make_unique<Generated>(std::move(generate), count, std::move(description));
}

}  // namespace hx::vision
