// SPDX-License-Identifier: MIT
/// @file Starting SoQt inside an existing QApplication, and its viewers as the window uses them.
#pragma once

class QWidget;
class SoNode;
class SoQtExaminerViewer;

namespace hx::gui {

/// Initialises SoQt (and with it Coin) once per process. A QApplication must exist.
void ensureSoQtInitialized();

/// An examiner viewer of `scene` filling `host` (which has a layout): a perspective camera,
/// the headlight on, the window's dark background. Delete it before `scene` goes.
SoQtExaminerViewer* makeSceneViewer(QWidget* host, SoNode* scene);

/// SoQt's GL viewport keeps a widget's initial size (about 100 x 30 pixels) until the window
/// is resized after it has been shown: `window` is nudged by a pixel once, when first shown.
void resizeViewportOnFirstShow(QWidget* window);

}  // namespace hx::gui
