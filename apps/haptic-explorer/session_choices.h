// SPDX-License-Identifier: MIT
/// @file The tool bar's choices: the method, the speed and how points are coloured, each a
/// combo box remembered between starts.
#pragma once

#include <QObject>

#include "core/method.h"
#include "explore/cloud_colours.h"

class QAction;
class QComboBox;
class QToolBar;

namespace hx::gui {

class SessionChoices : public QObject {
  Q_OBJECT

 public:
  /// Adds the combo boxes (named method, speed, colouring) to `tools`, `inspect` before the
  /// colouring, each set as last chosen.
  SessionChoices(QToolBar* tools, QAction* inspect);

  Method method() const;
  /// Shows `method` as chosen (a replay runs the recorded one), without a signal.
  void showMethod(Method method);
  /// Session seconds per wall-clock second; 0 for as fast as possible.
  double speed() const;
  explore::Colouring colouring() const;

 signals:
  void methodChosen(Method method);
  void speedChosen(double speed);
  void colouringChosen(explore::Colouring colouring);

 private:
  QComboBox* method_;
  QComboBox* speed_;
  QComboBox* colouring_;
};

}  // namespace hx::gui
