// SPDX-License-Identifier: MIT
#include "soqt_setup.h"

#include <Inventor/Qt/SoQt.h>
#include <QApplication>
#include <QWidget>

#include "core/error.h"

namespace hx::gui {

void ensureSoQtInitialized() {
  HX_ASSERT(QApplication::instance() != nullptr, "a QApplication must exist before SoQt starts");
  static bool initialized = false;
  if (initialized) return;
  // SoQt keeps the widget it is given as its top-level; a hidden widget that lives for the
  // whole process keeps that pointer valid however many windows come and go.
  static QWidget* anchor = new QWidget;
  SoQt::init(anchor);
  initialized = true;
}

}  // namespace hx::gui
