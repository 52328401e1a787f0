// SPDX-License-Identifier: MIT
/// @file Stereo frame sources behind one interface: image sequences (printf patterns such as
/// `L_%04d.png`, globs, list files), video files, live cameras (OpenCV's capture API), and anything that
/// renders frames (the simulator, sim/stereo_renderer.h).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "vision/stereo_frame.h"

namespace hx::vision {

struct FrameSourceCounters {
  long long frames = 0;
  long long dropped = 0;  ///< pairs where one side was missing, unreadable or of another size
};

class StereoSource {
 public:
  virtual ~StereoSource() = default;
  /// The next pair, or nothing at the end (finished()) or when a live pair did not come.
  virtual std::optional<StereoFrame> next() = 0;
  virtual bool finished() const = 0;
  /// The number of pairs, when known in advance (sequences, files).
  virtual std::optional<long long> size() const { return std::nullopt; }
  /// The size of the images, when known before the first pair (videos, cameras).
  virtual std::optional<cv::Size> imageSize() const { return std::nullopt; }
  virtual std::string description() const = 0;
  virtual const FrameSourceCounters& counters() const = 0;
  /// Live sources stamp frames with the time since they opened; this restarts that clock,
  /// so another stream (the glove) can share it.
  virtual void restartClock() {}
};

/// Image pairs named by printf patterns (`L_%04d.png`), globs (`left*.jpg`) or list files
/// (vision/image_files.h), paired by number, from the first number on, at `rate_hz`. A frame's
/// index is its images' number. A number only one side has, or an unreadable image, is a
/// dropped pair; description() says how the images paired.
/// @throws std::invalid_argument or FileError (vision::findImages(), vision::pairImages())
///   when a side names no image or the two sides do not pair.
std::unique_ptr<StereoSource> openImageSequence(const std::string& left, const std::string& right,
                                                double rate_hz = 30.0);

/// Two video files, frame by frame, timed by their frame rate from 0.
/// @throws std::runtime_error naming the file when one cannot be opened, has no frames, or the
///   two differ in size.
std::unique_ptr<StereoSource> openVideoPair(const std::string& left_file, const std::string& right_file);

/// Two live captures OpenCV opens by name, such as GStreamer pipelines
/// (`videotestsrc ! videoconvert ! appsink`) or network cameras, stamped as they arrive.
/// @throws std::runtime_error naming the capture that cannot be opened.
std::unique_ptr<StereoSource> openCapturePair(const std::string& left, const std::string& right);

/// Two live cameras by OpenCV device index, at 640 x 480.
/// @throws std::runtime_error when a camera cannot be opened.
std::unique_ptr<StereoSource> openCameraPair(int left_device, int right_device);

/// Frames made by a function (a renderer), `count` of them.
std::unique_ptr<StereoSource> makeGeneratedSource(std::function<StereoFrame(long long index)> generate,
                                                  long long count, std::string description);

}  // namespace hx::vision
