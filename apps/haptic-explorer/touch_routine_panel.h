// SPDX-License-Identifier: MIT
/// @file The touch routine of a live session, as the operator follows it: the calibration
/// sheet as printed with the next dot lit (or the table around it, for a free touch), the
/// finger named, the touches so far with how far each landed from its target, and at the end
/// the calibration they gave and what they left poorly observed.
#pragma once

#include <QImage>
#include <QWidget>

#include <vector>

#include "calibration/touch_calibration.h"
#include "explore/touch_collector.h"
#include "vision/calibration_sheet.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace hx::gui {

/// The sheet from above, as printed, with each dot's state drawn over it.
class SheetPicture : public QWidget {
  Q_OBJECT

 public:
  enum class DotState { kPending, kNext, kMade, kSkipped };
  inline static const QColor kNextColour{255, 140, 0};
  inline static const QColor kMadeColour{40, 170, 60};

  explicit SheetPicture(QWidget* parent = nullptr);
  void setSheet(const vision::CalibrationSheet& sheet);
  /// Per dot (dot n is states[n - 1]), and whether the prompt is a free touch on the table.
  void setStates(std::vector<DotState> states, bool table_next);
  /// Where dot `number` is drawn, in the widget's pixels.
  QPointF dotCentre(int number) const;
  QSize sizeHint() const override { return {240, 320}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QRectF pageRect() const;
  vision::CalibrationSheet sheet_;
  QImage page_;
  std::vector<DotState> states_;
  bool table_next_ = false;
};

class TouchRoutinePanel : public QWidget {
  Q_OBJECT

 public:
  explicit TouchRoutinePanel(QWidget* parent = nullptr);
  /// A routine on `sheet` begins: nothing touched yet.
  void begin(const vision::CalibrationSheet& sheet);
  /// The session's closing touches begin, on the same sheet: their rows follow the routine's,
  /// numbered C1, C2, ..., and showCalibration() then gives every row its residual.
  void beginClosing();
  /// The routine (or the closing touches) as it stands, after each batch of frames.
  void showRoutine(const explore::TouchCollector& routine);
  /// The routine is over: the calibration its touches gave, each touch's residual after it.
  void showCalibration(const calibration::HandCalibration& calibration);

  QString prompt() const;
  QString observed() const;
  /// "Skip this touch": enabled while the routine runs.
  QPushButton& skipButton() { return *skip_; }
  SheetPicture& sheetPicture() { return *picture_; }
  const QTableWidget& touchTable() const { return *table_; }

 signals:
  /// The operator cannot make the prompted touch.
  void skipRequested();

 private:
  SheetPicture* picture_;
  QLabel* prompt_;
  QTableWidget* table_;
  QLabel* observed_;
  QPushButton* skip_;
  int dots_ = 0;
  std::size_t shown_touches_ = 0;
  bool closing_ = false;
};

}  // namespace hx::gui
