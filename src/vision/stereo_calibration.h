// SPDX-License-Identifier: MIT
/// @file Chessboard stereo calibration: from image pairs of a chessboard to a StereoRig.
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "vision/frame_source.h"
#include "vision/stereo_rig.h"

namespace hx::vision {

struct ChessboardOptions {
  cv::Size inner_corners{9, 6};  ///< corners per row and column (the board's squares minus one)
  double square_m = 0.025;
  int min_pairs = 6;
};

struct StereoCalibrationResult {
  StereoRig rig;
  double rms_reprojection_px = 0.0;              ///< of the stereo fit, over both images
  double left_rms_px = 0.0, right_rms_px = 0.0;  ///< of each camera on its own
  int pairs_used = 0;
  std::vector<long long> pairs_skipped;  ///< frame indices where a side showed no board
};

/// Calibrates both cameras and their extrinsics from the pairs of `source`.
/// @throws std::runtime_error when fewer than `min_pairs` pairs show the whole board in both
///   images, naming how many did.
StereoCalibrationResult calibrateStereoFromChessboards(StereoSource& source,
                                                       const ChessboardOptions& options);

}  // namespace hx::vision
