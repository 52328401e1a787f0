// SPDX-License-Identifier: MIT
/// @file Session > Calibration by Touch: how well the session's calibration by touch fits its
/// touches (a chart of each touch's residual after it and held out of it, by finger, and the
/// table of all of them), what the touches left poorly observed, and saving it as the hand
/// calibration file that live sessions load.
#pragma once

#include <QDialog>
#include <QWidget>

#include <memory>
#include <vector>

#include "calibration/touch_calibration.h"

namespace Ui {
class HandCalibrationDialog;
}

namespace hx::gui {

/// One bar per touch, its residual after the calibration, in its finger's colour; a dot for
/// its held-out residual.
class TouchResidualChart : public QWidget {
  Q_OBJECT

 public:
  explicit TouchResidualChart(QWidget* parent = nullptr);
  void setResiduals(std::vector<calibration::TouchResidual> residuals);
  /// The top of the scale, mm: the largest residual shown, rounded up.
  double scale_mm() const { return scale_mm_; }
  QSize sizeHint() const override { return {560, 180}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<calibration::TouchResidual> residuals_;
  double scale_mm_ = 1.0;
};

class HandCalibrationDialog : public QDialog {
  Q_OBJECT

 public:
  /// `calibration` and `model` (the hand it is for) must outlive the dialog.
  HandCalibrationDialog(const calibration::HandCalibration& calibration, const hand::HandModel& model,
                        QWidget* parent = nullptr);
  ~HandCalibrationDialog() override;
  /// Writes the hand calibration file; false (and a message) when it cannot.
  bool save(const QString& file);

 private:
  std::unique_ptr<Ui::HandCalibrationDialog> ui_;
  const calibration::HandCalibration& calibration_;
  const hand::HandModel& model_;
};

}  // namespace hx::gui
