// SPDX-License-Identifier: MIT
/// @file The inspect tool: while it is on, the mouse on the 3D view picks and selects points
/// instead of turning the view. A click picks; a drag draws a rectangle (Shift adds to it).
#pragma once

#include <Inventor/SbBox2f.h>
#include <Inventor/SbVec2f.h>
#include <QObject>
#include <QPoint>

class QAction;
class QRubberBand;
class QWidget;

namespace hx::gui {

class InspectTool : public QObject {
  Q_OBJECT

 public:
  /// Watches `view`'s mouse while `toggle` is checked.
  InspectTool(QWidget* view, QAction* toggle);

 signals:
  /// Where the mouse clicked, in normalised viewport coordinates (0..1, y up).
  void clicked(const SbVec2f& at);
  void dragged(const SbBox2f& region, bool add);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  SbVec2f normalised(const QPoint& p) const;

  QWidget* view_;
  QAction* toggle_;
  QRubberBand* rubber_band_;
  QPoint press_position_;
  bool pressing_ = false;
};

}  // namespace hx::gui
