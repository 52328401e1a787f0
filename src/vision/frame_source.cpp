// SPDX-License-Identifier: MIT
#include "vision/frame_source.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>

#include "core/error.h"

namespace hx::vision {

namespace {

std::string formatPattern(const std::string& pattern, long long index) {
  char name[4096];
  std::snprintf(name, sizeof name, pattern.c_str(), static_cast<int>(index));
  return name;
}

void checkPattern(const std::string& pattern) {
  static const std::regex kOneInteger(R"(^[^%]*(%%[^%]*)*%0?\d*d([^%]*(%%[^%]*)*)$)");
  if (!std::regex_match(pattern, kOneInteger)) {
    throwInvalidArgument(
        "hx::vision::openImageSequence()",
        "expected a printf pattern with one integer conversion such as L_%04d.png, got '" + pattern + "'");
  }
}

class ImageSequence final : public StereoSource {
 public:
  ImageSequence(std::string left, std::string right, double rate_hz)
      : left_(std::move(left)), right_(std::move(right)), period_s_(1.0 / rate_hz) {
    // Count the pairs ahead, so long sequences can show progress.
    while (std::filesystem::exists(formatPattern(left_, count_)) ||
           std::filesystem::exists(formatPattern(right_, count_))) {
      ++count_;
    }
  }
  std::optional<StereoFrame> next() override {
    while (index_ < count_) {
      const long long index = index_++;
      StereoFrame frame;
      frame.index = index;
      frame.time = Timestamp::fromSeconds(index * period_s_);
      frame.left = cv::imread(formatPattern(left_, index), cv::IMREAD_COLOR);
      frame.right = cv::imread(formatPattern(right_, index), cv::IMREAD_COLOR);
      if (frame.left.empty() || frame.right.empty() || frame.left.size() != frame.right.size()) {
        ++counters_.dropped;
        continue;
      }
      ++counters_.frames;
      return frame;
    }
    return std::nullopt;
  }
  bool finished() const override { return index_ >= count_; }
  std::optional<long long> size() const override { return count_; }
  std::string description() const override { return "images " + left_ + " and " + right_; }
  const FrameSourceCounters& counters() const override { return counters_; }

 private:
  std::string left_, right_;
  double period_s_;
  long long count_ = 0, index_ = 0;
  FrameSourceCounters counters_;
};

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

std::unique_ptr<StereoSource> openImageSequence(const std::string& left_pattern,
                                                const std::string& right_pattern, double rate_hz) {
  checkPattern(left_pattern);
  checkPattern(right_pattern);
  return std::make_unique<ImageSequence>(left_pattern, right_pattern, rate_hz);
}

std::unique_ptr<StereoSource> openVideoPair(const std::string& left_file, const std::string& right_file) {
  cv::VideoCapture left(left_file), right(right_file);
  if (!left.isOpened()) throw std::runtime_error("cannot open the video " + left_file);
  if (!right.isOpened()) throw std::runtime_error("cannot open the video " + right_file);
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

std::unique_ptr<StereoSource> makeGeneratedSource(std::function<StereoFrame(long long index)> generate,
                                                  long long count, std::string description) {
  return std::make_unique<Generated>(std::move(generate), count, std::move(description));
}

}  // namespace hx::vision
