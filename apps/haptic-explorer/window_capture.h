// SPDX-License-Identifier: MIT
/// @file Capturing a window with its OpenGL content.
///
/// QWidget::grab() leaves OpenGL areas black under Xvfb (docs/platform.md), so the GL
/// framebuffer of each SoQt viewer is read back from its context and painted over the grab.
#pragma once

#include <QImage>

#include <vector>

class QWidget;
class SoQtViewer;

namespace hx::gui {

/// The image of `window` with the GL content of `viewers` composited at their places.
QImage captureWindow(QWidget* window, const std::vector<SoQtViewer*>& viewers);

/// The pixels of one viewer's GL framebuffer, at the viewport's real size.
QImage captureViewer(SoQtViewer* viewer);

}  // namespace hx::gui
