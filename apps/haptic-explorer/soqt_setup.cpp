// SPDX-License-Identifier: MIT
#include "soqt_setup.h"

#include <Inventor/Qt/SoQt.h>
#include <Inventor/Qt/viewers/SoQtExaminerViewer.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <QApplication>
#include <QEvent>
#include <QLayout>
#include <QTimer>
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

SoQtExaminerViewer* makeSceneViewer(QWidget* host, SoNode* scene) {
  auto* viewer = new SoQtExaminerViewer(host);
  viewer->setSceneGraph(scene);
  viewer->setBackgroundColor(SbColor(0.16f, 0.19f, 0.23f));
  viewer->setHeadlight(TRUE);
  viewer->setCameraType(SoPerspectiveCamera::getClassTypeId());
  // Translucent shapes (the fitted parts, a solid's true surface) blend back to front.
  viewer->setTransparencyType(SoGLRenderAction::SORTED_OBJECT_BLEND);
  host->layout()->addWidget(viewer->getWidget());
  return viewer;
}

namespace {

class FirstShowNudge : public QObject {
 public:
  explicit FirstShowNudge(QWidget* window) : QObject(window), window_(window) {
    window->installEventFilter(this);
  }

  bool eventFilter(QObject* watched, QEvent* event) override {
    if (watched != window_ || event->type() != QEvent::Show) return false;
    window_->removeEventFilter(this);
    QTimer::singleShot(0, window_, [window = window_] {
      const QSize size = window->size();
      window->resize(size.width() + 1, size.height());
      QTimer::singleShot(0, window, [window, size] { window->resize(size); });
    });
    return false;
  }

 private:
  QWidget* window_;
};

}  // namespace

void resizeViewportOnFirstShow(QWidget* window) { new FirstShowNudge(window); }

}  // namespace hx::gui
