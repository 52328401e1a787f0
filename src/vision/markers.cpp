// SPDX-License-Identifier: MIT
#include "vision/markers.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>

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

// A connected component's statistics, summed from its label image.
struct Component {
  int area = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box, inclusive
  std::uint64_t sum_x = 0, sum_y = 0;
};

// OpenCV 4.6's connectedComponentsWithStats takes twelve times as long as its labelling
// alone (121 against 10 us on a 140-pixel square, measured here), which made it most of the
// tracker's time. So the components are labelled by OpenCV and their statistics summed here,
// in one pass; they are the same numbers, in the same order.
std::vector<Component> componentsOf(const cv::Mat& mask) {
  cv::Mat components;
  const int count = cv::connectedComponents(mask, components, 8, CV_32S);
  std::vector<Component> found(static_cast<std::size_t>(std::max(count, 1)));
  for (int y = 0; y < components.rows; ++y) {
    const int* row = components.ptr<int>(y);
    for (int x = 0; x < components.cols; ++x) {
      if (row[x] == 0) continue;
      Component& c = found[static_cast<std::size_t>(row[x])];
      if (c.area == 0) {
        c.x0 = c.x1 = x;
        c.y0 = y;
      }
      ++c.area;
      c.x0 = std::min(c.x0, x);
      c.x1 = std::max(c.x1, x);
      c.y1 = y;
      c.sum_x += static_cast<std::uint64_t>(x);
      c.sum_y += static_cast<std::uint64_t>(y);
    }
  }
  return found;
}

void findBlobsOf(const cv::Mat& labels, ColourBit bit, MarkerColour colour, const BlobOptions& options,
                 const cv::Rect& area, std::vector<MarkerBlob>& blobs) {
  cv::Mat mask;
  cv::compare(labels(area) & bit, 0, mask, cv::CMP_NE);
  const std::vector<Component> components = componentsOf(mask);
  for (std::size_t i = 1; i < components.size(); ++i) {
    const Component& c = components[i];
    if (c.area < options.min_area || c.area > options.max_area) continue;
    const cv::Rect box(c.x0 + area.x, c.y0 + area.y, c.x1 - c.x0 + 1, c.y1 - c.y0 + 1);
    if (yellowSurround(labels, box) < options.min_yellow_surround) continue;
    const double n = c.area;
    blobs.push_back(
        {colour,
         Vector2(static_cast<double>(c.sum_x) / n + area.x, static_cast<double>(c.sum_y) / n + area.y),
         c.area, box});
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
