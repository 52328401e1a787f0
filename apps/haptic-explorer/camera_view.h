// SPDX-License-Identifier: MIT
/// @file The camera views beside the 3D view: the left and the right image, with the
/// segmentation masks (yellow, red, green), the detected marker blobs and the markers
/// projected from the tracker's pose overlaid, and the tracker's state.
#pragma once

#include <QCheckBox>
#include <QLabel>
#include <QWidget>

#include <optional>

#include "core/transform.h"
#include "vision/band_spec.h"
#include "vision/band_tracker.h"
#include "vision/segmentation.h"
#include "vision/stereo_frame.h"
#include "vision/stereo_rig.h"

namespace hx::gui {

class CameraView : public QWidget {
  Q_OBJECT

 public:
  explicit CameraView(QWidget* parent = nullptr);
  /// Shows one stereo pair and the tracker's result for it: its state, and with a pose the
  /// band's markers projected from it. The masks are segmented with `colours`, the tracker's
  /// (learned in a room's light, they are not the band spec's).
  void show(const vision::StereoFrame& frame, const vision::BandSpec& band,
            const vision::BandColours& colours, const vision::StereoRig& rig,
            const vision::TrackResult& track);

 private:
  QImage picture(const cv::Mat& bgr, const vision::BandSpec& band, const vision::Camera& camera,
                 const std::optional<Transform3>& T_camera_band) const;

  QLabel* left_ = nullptr;
  QLabel* right_ = nullptr;
  QLabel* state_ = nullptr;
  QCheckBox* masks_ = nullptr;
  QCheckBox* detected_ = nullptr;
  QCheckBox* markers_ = nullptr;
  std::optional<vision::Segmenter> segmenter_;
  vision::BandColours segmented_colours_;  // the colours segmenter_ was made with
};

}  // namespace hx::gui
