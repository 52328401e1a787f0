// SPDX-License-Identifier: MIT
#include "window_capture.h"

#include <Inventor/Qt/viewers/SoQtViewer.h>
#include <QGLWidget>
#include <QPainter>
#include <QWidget>

namespace hx::gui {

QImage captureViewer(SoQtViewer* viewer) {
  auto* gl = qobject_cast<QGLWidget*>(viewer->getGLWidget());
  if (gl == nullptr) return {};
  // Render once more so the back buffer holds a finished frame, then read it back.
  gl->makeCurrent();
  viewer->render();
  return gl->grabFrameBuffer();
}

QImage captureWindow(QWidget* window, const std::vector<SoQtViewer*>& viewers) {
  QImage image = window->grab().toImage().convertToFormat(QImage::Format_RGB32);
  QPainter painter(&image);
  for (SoQtViewer* viewer : viewers) {
    QWidget* gl = viewer->getGLWidget();
    if (gl == nullptr || !gl->isVisible()) continue;
    const QImage frame = captureViewer(viewer);
    const QPoint origin = gl->mapTo(window, QPoint(0, 0));
    painter.drawImage(QRect(origin, gl->size()), frame);
  }
  painter.end();
  return image;
}

}  // namespace hx::gui
