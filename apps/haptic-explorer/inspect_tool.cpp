// SPDX-License-Identifier: MIT
#include "inspect_tool.h"

#include <QAction>
#include <QMouseEvent>
#include <QRubberBand>
#include <QWidget>

namespace hx::gui {

InspectTool::InspectTool(QWidget* view, QAction* toggle)
    : QObject(view),
      view_(view),
      toggle_(toggle),
      rubber_band_(new QRubberBand(QRubberBand::Rectangle, view)) {
  view->installEventFilter(this);
}

SbVec2f InspectTool::normalised(const QPoint& p) const {
  return SbVec2f(static_cast<float>(p.x()) / static_cast<float>(std::max(view_->width(), 1)),
                 1.0f - static_cast<float>(p.y()) / static_cast<float>(std::max(view_->height(), 1)));
}

bool InspectTool::eventFilter(QObject* watched, QEvent* event) {
  if (watched != view_ || !toggle_->isChecked()) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton) return true;
      press_position_ = mouse->pos();
      pressing_ = true;
      rubber_band_->setGeometry(QRect(press_position_, QSize()));
      rubber_band_->show();
      return true;
    }
    case QEvent::MouseMove:
      if (pressing_)
        rubber_band_->setGeometry(
            QRect(press_position_, static_cast<QMouseEvent*>(event)->pos()).normalized());
      return true;
    case QEvent::MouseButtonRelease: {
      if (!pressing_) return true;
      pressing_ = false;
      rubber_band_->hide();
      auto* mouse = static_cast<QMouseEvent*>(event);
      const QRect dragged_over = QRect(press_position_, mouse->pos()).normalized();
      if (dragged_over.width() < 4 && dragged_over.height() < 4) {
        emit clicked(normalised(mouse->pos()));
      } else {
        const SbVec2f a = normalised(dragged_over.bottomLeft()), b = normalised(dragged_over.topRight());
        emit dragged(SbBox2f(a[0], a[1], b[0], b[1]), mouse->modifiers() & Qt::ShiftModifier);
      }
      return true;
    }
    case QEvent::MouseButtonDblClick:
      return true;
    default:
      return false;
  }
}

}  // namespace hx::gui
