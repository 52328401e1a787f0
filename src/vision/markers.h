// SPDX-License-Identifier: MIT
/// @file Marker blobs in one image: red and green connected components that lie inside
/// yellow (the paper accepts only those).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "vision/band_spec.h"
#include "vision/stereo_rig.h"

namespace hx::vision {

struct MarkerBlob {
  MarkerColour colour = MarkerColour::kRed;
  Vector2 uv = Vector2::Zero();  ///< centroid, pixels
  int area = 0;                  ///< pixels
  cv::Rect box;
};

struct BlobOptions {
  int min_area = 6;
  int max_area = 4000;
  /// Of the pixels in a ring around the blob that are not marker colours, at least this
  /// fraction must be yellow.
  double min_yellow_surround = 0.45;
};

/// The image area (pixels) of a marker square seen by `camera` with the band at
/// `T_camera_band`: what its blob covers when nothing hides it. Zero when a corner is behind
/// the camera.
double projectedMarkerArea(const Camera& camera, const Transform3& T_camera_band, const BandSpec& spec,
                           const BandMarker& marker);

/// The marker blobs in a label image (segmentation.h), within `roi` if given.
std::vector<MarkerBlob> findMarkerBlobs(const cv::Mat& labels, const BlobOptions& options = {},
                                        const cv::Rect& roi = cv::Rect());

/// Moves each blob's centre from the centroid of its labelled pixels to the centroid of its
/// share of marker colour: read in the BGR image (`bgr`, whose labels these are), on the blob's
/// pixels and one more around them, as a pixel's place between the marker's chromaticity and
/// the yellow's around it (chromaticity, so that the band's shading does not count). A label says only "in"
/// or "out", and in noise the pixels on a marker's edge flip between the two; the share changes smoothly with
/// the noise, so the centre moves less (docs/vision.md). Reads only within `area` (the labelled region; the
/// whole image when empty); a blob without enough yellow around it keeps its centre.
void refineBlobCentres(const cv::Mat& bgr, const cv::Mat& labels, const cv::Rect& area,
                       std::vector<MarkerBlob>& blobs);

}  // namespace hx::vision
