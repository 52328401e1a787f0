// SPDX-License-Identifier: MIT
/// @file Choosing live devices: the glove port and profile, its calibration file, the
/// cameras and their stereo calibration, the band's colours (learned here from the cameras on
/// request), the operator's hand. Remembered between starts.
#pragma once

#include <QDialog>

#include <memory>

#include "explore/live_exploration.h"

namespace Ui {
class LiveDialog;
}

namespace hx::gui {

class LiveDialog : public QDialog {
  Q_OBJECT

 public:
  explicit LiveDialog(QWidget* parent = nullptr);
  ~LiveDialog() override;
  /// What the fields say, with the method given.
  explore::LiveSetup setup(Method method) const;
  /// The setup last started, as the dialog would open with it.
  static explore::LiveSetup rememberedSetup(Method method);
  /// Learns the band's colours from the cameras the fields name (up to a second of pairs),
  /// writes them into the colours field's file (a new one beside the settings when it is
  /// empty) and says what it learned, or why not, under the field.
  void learnBandColours();

 private:
  void remember() const;

  std::unique_ptr<Ui::LiveDialog> ui_;  // ui/live_dialog.ui
};

}  // namespace hx::gui
