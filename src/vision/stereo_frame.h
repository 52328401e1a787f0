// SPDX-License-Identifier: MIT
/// @file A timestamped stereo pair, as every frame source yields it.
#pragma once

#include <opencv2/core.hpp>

#include <optional>

#include "core/clock.h"
#include "core/transform.h"

namespace hx::vision {

/// The brightness of a whole image, as the frame check reads it.
struct ImageLevels {
  double mean = 0.0;        ///< over all pixels and channels, 0..255
  long long saturated = 0;  ///< pixels at 250 or above in every channel
};

/// A rectangle of each image of a pair, in pixels; empty for none.
struct FrameRegions {
  cv::Rect left, right;
};

/// What the pipeline read of a frame: the region of each image its tracker read, and the
/// whole images' levels that the frame check read. A recording that keeps these pixels and
/// levels gives the same result when the frame is tracked again in the same state.
struct FrameRead {
  FrameRegions regions;
  ImageLevels left_levels, right_levels;
};

struct StereoFrame {
  Timestamp time;
  long long index = 0;
  cv::Mat left, right;  ///< BGR, 8 bit
  /// Live cameras: how far apart the two images were grabbed (seconds). A pair grabbed too
  /// far apart shows the band at two different places: it is not a stereo pair.
  std::optional<double> grab_skew_s;
  /// The band's true pose, when a simulator made the frame and the band is in it.
  std::optional<Transform3> T_left_band_true;
  /// Simulator truth: whether the band can be seen at all (false when it is out of view or
  /// hidden), so tests can tell a correct "lost" from a wrong one.
  std::optional<bool> band_visible_true;
  /// A frame replayed from a session that kept only what was read of it (`roi` frames): what
  /// was kept (each image is black elsewhere); none for a whole frame.
  std::optional<FrameRead> kept;
};

}  // namespace hx::vision
