// SPDX-License-Identifier: MIT
/// @file Flags bad camera frames before the tracker sees them: a missing image, a wrong
/// resolution, a black or saturated image, a frame out of order; and counts dropped frames
/// (gaps in the frame numbers) and rejects live pairs grabbed too far apart. A rejected frame gives no pose,
/// so no contact uses it.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <optional>
#include <vector>

#include "vision/stereo_frame.h"

namespace hx::vision {

enum class FrameFault {
  kNone = 0,
  kMissingImage,
  kWrongSize,
  kBlack,
  kSaturated,
  kOutOfOrder,
  kUnsynchronised
};
/// "none", "missing image", "wrong size", "black", "saturated", "out of order", "unsynchronised".
const char* frameFaultName(FrameFault fault);

struct FrameValidatorOptions {
  /// An image whose mean brightness (0..255) is below this is black (a covered lens, a dead camera).
  double black_mean = 8.0;
  /// An image with more than this fraction of pixels at 250 or above in every channel is
  /// saturated (a lamp in view, an exposure gone wrong).
  double saturated_fraction = 0.6;
  /// Live pairs whose images were grabbed further apart than this are no stereo pair: at
  /// 0.5 m/s a band moves 5 mm in 10 ms.
  double max_grab_skew_s = 0.010;
};

/// The levels of a BGR image (8 bit) that the black and saturated checks compare.
ImageLevels imageLevels(const cv::Mat& bgr);

/// Counters for the status line and the session report.
struct FrameCounters {
  long long frames = 0, accepted = 0;
  long long missing_image = 0, wrong_size = 0, black = 0, saturated = 0, out_of_order = 0, unsynchronised = 0;
  long long dropped = 0;  ///< frames that never came: gaps in the frame numbers
  /// A replay of a session that kept only the band's region (`roi` frames): the numbers of the
  /// frames whose tracker read beyond what was kept, and was tracked from the kept part alone
  /// (a replay with another method than the recorded one).
  std::vector<long long> beyond_kept;
  long long rejected() const {
    return missing_image + wrong_size + black + saturated + out_of_order + unsynchronised;
  }
};

class FrameValidator {
 public:
  /// `image_size` is the calibration's: every image must have it.
  explicit FrameValidator(cv::Size image_size, FrameValidatorOptions options = {});
  /// The first fault of the pair (left image first), or kNone.
  FrameFault validate(const StereoFrame& frame);
  const FrameCounters& counters() const { return counters_; }
  /// The levels of the last frame's images, left then right, when it was accepted.
  const std::array<ImageLevels, 2>& lastLevels() const { return levels_; }
  /// Notes a frame whose tracker read beyond its kept regions (FrameCounters::beyond_kept).
  void countBeyondKept(long long index) { counters_.beyond_kept.push_back(index); }

 private:
  FrameFault imageFault(const cv::Mat& image, const ImageLevels* kept_levels, ImageLevels& levels) const;

  cv::Size image_size_;
  FrameValidatorOptions options_;
  FrameCounters counters_;
  std::array<ImageLevels, 2> levels_;
  std::optional<long long> last_index_;
  std::optional<Timestamp> last_time_;
};

}  // namespace hx::vision
