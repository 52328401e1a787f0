// SPDX-License-Identifier: MIT
/// @file The lossless image format of `roi` session frames: quick enough to keep up with a
/// 30 Hz pair on a fraction of a core, where PNG is not.
///
/// Camera noise sets a floor for lossless storage: no codec gets far below half the raw size.
/// What differs is the time. On the band regions of the `lab` profile (docs/sessions.md), PNG
/// at level 1 takes 2.6 ms a region for 0.59 of the raw size, FFV1 16 ms a whole image for 0.48,
/// and this format 0.19 ms for 0.50: each byte is predicted from the mean of its left and upper
/// neighbours in the same channel (PNG's "average" filter), and the residuals are compressed by
/// Zstandard at level 1, whose Huffman stage takes what the noise leaves.
///
/// A blob is "HXZ1", the width and the height (4 bytes each, little-endian), then one Zstandard
/// frame of width x height x 3 residual bytes, row by row in BGR order.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace hx::record {

/// @throws std::invalid_argument when `bgr` is not an 8-bit, 3-channel image.
std::vector<unsigned char> encodeFrameImage(const cv::Mat& bgr);
/// Whether `bytes` begin as encodeFrameImage() writes (and not, say, as a PNG).
bool isFrameImage(const std::vector<unsigned char>& bytes);
/// The image back, bit for bit.
/// @throws std::invalid_argument saying what is wrong with `bytes`.
cv::Mat decodeFrameImage(const std::vector<unsigned char>& bytes);

}  // namespace hx::record
