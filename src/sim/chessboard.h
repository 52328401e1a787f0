// SPDX-License-Identifier: MIT
/// @file Synthetic chessboard views for testing stereo calibration against a known rig.
#pragma once

#include <opencv2/core.hpp>

#include "core/transform.h"
#include "vision/stereo_frame.h"
#include "vision/stereo_rig.h"

namespace hx::sim {

/// Both images of a chessboard with `inner_corners` inner corners and squares of
/// `square_m`, whose first inner corner is the origin of its frame (x along rows, y down
/// the columns, z into the board), at `T_left_board`. Lens distortion is not rendered: use
/// a rig without it.
vision::StereoFrame renderChessboard(const vision::StereoRig& rig, const cv::Size& inner_corners,
                                     double square_m, const Transform3& T_left_board, long long index);

}  // namespace hx::sim
