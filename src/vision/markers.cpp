// SPDX-License-Identifier: MIT
#include "vision/markers.h"

#include <opencv2/imgproc.hpp>

#include "vision/segmentation.h"

namespace hx::vision {

namespace {

// The fraction of yellow among the non-marker pixels of a ring around `box`.
double yellowSurround(const cv::Mat& labels, const cv::Rect& box) {
  const int margin = std::max(2, std::min(box.width, box.height) / 3);
  const cv::Rect outer =
      cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
      cv::Rect(0, 0, labels.cols, labels.rows);
  int yellow = 0, other = 0;
  for (int y = outer.y; y < outer.y + outer.height; ++y) {
    const std::uint8_t* row = labels.ptr<std::uint8_t>(y);
    for (int x = outer.x; x < outer.x + outer.width; ++x) {
      if (box.contains({x, y})) continue;
      const std::uint8_t label = row[x];
      if (label & (kRedBit | kGreenBit)) continue;
      if (label & kYellowBit) {
        ++yellow;
      } else {
        ++other;
      }
    }
  }
  return yellow + other == 0 ? 0.0 : static_cast<double>(yellow) / (yellow + other);
}

void findBlobsOf(const cv::Mat& labels, ColourBit bit, MarkerColour colour, const BlobOptions& options,
                 const cv::Rect& area, std::vector<MarkerBlob>& blobs) {
  cv::Mat mask;
  cv::compare(labels(area) & bit, 0, mask, cv::CMP_NE);
  cv::Mat components, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, components, stats, centroids, 8, CV_32S);
  for (int i = 1; i < count; ++i) {
    const int blob_area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (blob_area < options.min_area || blob_area > options.max_area) continue;
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT) + area.x,
                       stats.at<int>(i, cv::CC_STAT_TOP) + area.y, stats.at<int>(i, cv::CC_STAT_WIDTH),
                       stats.at<int>(i, cv::CC_STAT_HEIGHT));
    if (yellowSurround(labels, box) < options.min_yellow_surround) continue;
    blobs.push_back({colour,
                     Vector2(centroids.at<double>(i, 0) + area.x, centroids.at<double>(i, 1) + area.y),
                     blob_area, box});
  }
}

}  // namespace

double projectedMarkerArea(const Camera& camera, const Transform3& T_camera_band, const BandSpec& spec,
                           const BandMarker& marker) {
  Vector2 uv[4];
  const std::array<Vector3, 4> corners = markerCorners(spec, marker);
  for (int c = 0; c < 4; ++c) {
    const auto projected = camera.project(T_camera_band * corners[c]);
    if (!projected) return 0.0;
    uv[c] = *projected;
  }
  double twice = 0.0;  // the shoelace formula
  for (int c = 0; c < 4; ++c) twice += uv[c].x() * uv[(c + 1) % 4].y() - uv[(c + 1) % 4].x() * uv[c].y();
  return std::abs(twice) / 2.0;
}

std::vector<MarkerBlob> findMarkerBlobs(const cv::Mat& labels, const BlobOptions& options,
                                        const cv::Rect& roi) {
  const cv::Rect full(0, 0, labels.cols, labels.rows);
  const cv::Rect area = roi.area() > 0 ? (roi & full) : full;
  std::vector<MarkerBlob> blobs;
  if (area.area() == 0) return blobs;
  findBlobsOf(labels, kRedBit, MarkerColour::kRed, options, area, blobs);
  findBlobsOf(labels, kGreenBit, MarkerColour::kGreen, options, area, blobs);
  return blobs;
}

}  // namespace hx::vision
