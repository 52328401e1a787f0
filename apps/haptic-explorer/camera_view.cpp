// SPDX-License-Identifier: MIT
#include "camera_view.h"

#include <QHBoxLayout>
#include <QSettings>
#include <QVBoxLayout>
#include <opencv2/imgproc.hpp>

#include "vision/markers.h"

namespace hx::gui {

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  left_ = new QLabel(tr("left camera"));
  left_->setObjectName("left_camera");
  right_ = new QLabel(tr("right camera"));
  right_->setObjectName("right_camera");
  for (QLabel* label : {left_, right_}) {
    // The images scale with the dock (show() fits them to the label): a laptop's screen holds
    // both at a quarter of their size, a large one at full size.
    label->setMinimumSize(160, 120);
    label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
    label->setAlignment(Qt::AlignCenter);
    layout->addWidget(label, 1);
  }
  auto* toggles = new QHBoxLayout;
  masks_ = new QCheckBox(tr("Masks"));
  detected_ = new QCheckBox(tr("Detected markers"));
  markers_ = new QCheckBox(tr("Model markers"));
  QSettings settings;
  masks_->setChecked(settings.value("cameras/masks", true).toBool());
  detected_->setChecked(settings.value("cameras/detected", true).toBool());
  markers_->setChecked(settings.value("cameras/markers", true).toBool());
  connect(masks_, &QCheckBox::toggled, this, [](bool on) { QSettings().setValue("cameras/masks", on); });
  connect(detected_, &QCheckBox::toggled, this,
          [](bool on) { QSettings().setValue("cameras/detected", on); });
  connect(markers_, &QCheckBox::toggled, this, [](bool on) { QSettings().setValue("cameras/markers", on); });
  toggles->addWidget(masks_);
  toggles->addWidget(detected_);
  toggles->addWidget(markers_);
  layout->addLayout(toggles);
  state_ = new QLabel(tr("tracker: no frame yet"));
  state_->setObjectName("tracker_state");
  state_->setTextFormat(Qt::RichText);
  // Why the band was lost can be a long sentence: it wraps, rather than widen the dock for good.
  state_->setWordWrap(true);
  layout->addWidget(state_);
}

QImage CameraView::picture(const cv::Mat& bgr, const vision::BandSpec& band, const vision::Camera& camera,
                           const std::optional<Transform3>& T_camera_band) const {
  cv::Mat shown = bgr.clone();
  cv::Mat labels;
  if ((masks_->isChecked() || detected_->isChecked()) && segmenter_) segmenter_->segment(bgr, labels);
  if (masks_->isChecked() && !labels.empty()) {
    // Paint each class in a pure colour over a dimmed image, as a person reads masks.
    shown *= 0.5;
    shown.setTo(cv::Scalar(0, 230, 255), labels == vision::kYellowBit);
    shown.setTo(cv::Scalar(0, 0, 255), labels == vision::kRedBit);
    shown.setTo(cv::Scalar(0, 255, 0), labels == vision::kGreenBit);
  }
  if (detected_->isChecked() && !labels.empty()) {
    // The blobs the tracker's detector finds in this image: boxes, in the marker's colour.
    for (const vision::MarkerBlob& blob : vision::findMarkerBlobs(labels)) {
      cv::rectangle(
          shown, blob.box + cv::Size(2, 2) - cv::Point(1, 1),
          blob.colour == vision::MarkerColour::kGreen ? cv::Scalar(0, 200, 0) : cv::Scalar(0, 0, 230), 1);
    }
  }
  if (markers_->isChecked() && T_camera_band) {
    for (const vision::BandMarker& marker : band.markers()) {
      const Vector3 p = *T_camera_band * marker.p_band;
      if ((T_camera_band->linear() * marker.n_band).dot(-p.normalized()) <= 0.0) continue;  // facing away
      if (const auto uv = camera.project(p)) {
        cv::circle(
            shown, cv::Point(static_cast<int>(uv->x()), static_cast<int>(uv->y())), 6,
            marker.colour == vision::MarkerColour::kGreen ? cv::Scalar(0, 255, 0) : cv::Scalar(255, 255, 255),
            1, cv::LINE_AA);
      }
    }
  }
  cv::Mat rgb;
  cv::cvtColor(shown, rgb, cv::COLOR_BGR2RGB);
  return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888).copy();
}

void CameraView::show(const vision::StereoFrame& frame, const vision::BandSpec& band,
                      const vision::BandColours& colours, const vision::StereoRig& rig,
                      const vision::TrackResult& track) {
  const std::optional<Transform3>& T_left_band = track.T_left_band;
  if (!segmenter_ || !(segmented_colours_ == colours)) {
    segmenter_.emplace(colours);
    segmented_colours_ = colours;
  }
  if (frame.left.empty()) return;
  const std::optional<Transform3> T_right_band =
      T_left_band ? std::optional<Transform3>(rig.T_right_left * *T_left_band) : std::nullopt;
  const QSize size = left_->size();
  left_->setPixmap(QPixmap::fromImage(picture(frame.left, band, rig.left, T_left_band)
                                          .scaled(size, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
  right_->setPixmap(QPixmap::fromImage(picture(frame.right, band, rig.right, T_right_band)
                                           .scaled(size, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
  // Initialized and tracking read green, lost red, as a person scans a status light.
  const char* colour = track.status == vision::TrackingStatus::kLost ? "#d03020" : "#20a040";
  QString text = tr("tracker: <b style='color:%1'>%2</b>, quality %3, %4 markers")
                     .arg(colour, vision::statusName(track.status))
                     .arg(track.quality, 0, 'f', 2)
                     .arg(track.markers_used);
  if (track.status == vision::TrackingStatus::kLost && !track.why_lost.empty()) {
    text += " (" + QString::fromStdString(track.why_lost).toHtmlEscaped() + ")";
  }
  // A replayed roi frame is black outside what was kept: say so, or it looks like a fault.
  if (frame.kept) text += tr("; recorded as the band's region only: the rest of the images was not kept");
  state_->setText(text);
}

}  // namespace hx::gui
