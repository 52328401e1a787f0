// SPDX-License-Identifier: MIT
/// @file Choosing live devices: the glove port and profile, its calibration file, the
/// cameras and their stereo calibration, the operator's hand. Remembered between starts.
#pragma once

#include <QDialog>

#include "explore/live_exploration.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLineEdit;

namespace hx::gui {

class LiveDialog : public QDialog {
  Q_OBJECT

 public:
  explicit LiveDialog(QWidget* parent = nullptr);
  /// What the fields say, with the method given.
  explore::LiveSetup setup(Method method) const;

 private:
  QLineEdit* addFileRow(QFormLayout* form, const QString& title, const QString& key, const QString& filter);
  void remember() const;

  QLineEdit* glove_ = nullptr;
  QComboBox* profile_ = nullptr;
  QLineEdit* glove_calibration_ = nullptr;
  QLineEdit* cameras_ = nullptr;
  QDoubleSpinBox* frame_rate_ = nullptr;
  QLineEdit* stereo_calibration_ = nullptr;
  QDoubleSpinBox* hand_length_ = nullptr;
  QDoubleSpinBox* hand_breadth_ = nullptr;
};

}  // namespace hx::gui
