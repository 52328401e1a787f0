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
// A pixel's chromaticity, scaled to 0..255: its colour without its brightness, so that the
// band's shading (darker where it turns away from the light) does not pass for marker colour.
cv::Vec3d chromaticity(const cv::Vec3b& bgr) {
  const cv::Vec3d c(bgr);
  return c * (255.0 / (c[0] + c[1] + c[2] + 3.0));
}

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

void refineBlobCentres(const cv::Mat& bgr, const cv::Mat& labels, const cv::Rect& area,
                       std::vector<MarkerBlob>& blobs) {
  CV_Assert(bgr.type() == CV_8UC3 && labels.type() == CV_8U && bgr.size() == labels.size());
  const cv::Rect whole(0, 0, bgr.cols, bgr.rows);
  const cv::Rect region = area.area() > 0 ? (area & whole) : whole;
  constexpr int kPad = 2;  // the rim around the blob's box where the yellow is read
  for (MarkerBlob& blob : blobs) {
    const std::uint8_t bit = blob.colour == MarkerColour::kRed ? kRedBit : kGreenBit;
    const cv::Rect window = cv::Rect(blob.box.x - kPad, blob.box.y - kPad, blob.box.width + 2 * kPad,
                                     blob.box.height + 2 * kPad) &
                            region;
    // The marker's chromaticity from its labelled pixels, the yellow's from the window's rim.
    cv::Vec3d marker(0, 0, 0), yellow(0, 0, 0);
    int markers = 0, yellows = 0;
    for (int y = window.y; y < window.y + window.height; ++y) {
      const std::uint8_t* label = labels.ptr<std::uint8_t>(y);
      const cv::Vec3b* colour = bgr.ptr<cv::Vec3b>(y);
      for (int x = window.x; x < window.x + window.width; ++x) {
        if ((label[x] & bit) && blob.box.contains({x, y})) {
          marker += chromaticity(colour[x]);
          ++markers;
        } else if (label[x] == kYellowBit && !blob.box.contains({x, y})) {
          yellow += chromaticity(colour[x]);
          ++yellows;
        }
      }
    }
    if (markers == 0 || yellows < 8) continue;
    marker /= markers;
    yellow /= yellows;
    const cv::Vec3d towards_yellow = yellow - marker;
    const double contrast2 = towards_yellow.dot(towards_yellow);
    if (contrast2 < 10.0 * 10.0) continue;  // too alike to tell shares apart
    // Only the blob's pixels and the edge around them are read.
    cv::Mat1b support(window.size(), std::uint8_t{0});
    for (int y = std::max(window.y, blob.box.y); y < std::min(window.br().y, blob.box.br().y); ++y) {
      const std::uint8_t* label = labels.ptr<std::uint8_t>(y);
      for (int x = std::max(window.x, blob.box.x); x < std::min(window.br().x, blob.box.br().x); ++x)
        if (label[x] & bit) support(y - window.y, x - window.x) = 1;
    }
    cv::dilate(support, support, cv::Mat());
    double sum_w = 0.0, sum_x = 0.0, sum_y = 0.0;
    for (int y = window.y; y < window.y + window.height; ++y) {
      const std::uint8_t* label = labels.ptr<std::uint8_t>(y);
      const cv::Vec3b* colour = bgr.ptr<cv::Vec3b>(y);
      for (int x = window.x; x < window.x + window.width; ++x) {
        if (!support(y - window.y, x - window.x)) continue;
        if (label[x] & (kRedBit | kGreenBit) & ~bit) continue;
        const cv::Vec3d v = chromaticity(colour[x]) - marker;
        const double s = v.dot(towards_yellow) / contrast2;
        // Its place between the marker (0) and the yellow (1) is its share of yellow; pixels of
        // neither colour (a finger, the room) count for nothing.
        const double off2 = v.dot(v) - s * s * contrast2;
        if (off2 > 0.36 * contrast2) continue;
        const double w = std::clamp(1.0 - s, 0.0, 1.0);
        sum_w += w;
        sum_x += w * x;
        sum_y += w * y;
      }
    }
    if (sum_w < 0.5 * blob.area) continue;
    blob.uv = Vector2(sum_x / sum_w, sum_y / sum_w);
  }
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
