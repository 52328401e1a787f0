// SPDX-License-Identifier: MIT
/// @file A timestamped stereo pair, as every frame source yields it.
#pragma once

#include <opencv2/core.hpp>

#include <optional>

#include "core/clock.h"
#include "core/transform.h"

namespace hx::vision {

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
};

}  // namespace hx::vision
