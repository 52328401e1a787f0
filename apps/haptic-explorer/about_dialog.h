// SPDX-License-Identifier: MIT
/// @file Help > About: the version, the paper, where sessions are recorded, what it is built with.
#pragma once

#include <QDialog>

#include <memory>

namespace Ui {
class AboutDialog;
}

namespace hx::gui {

class AboutDialog : public QDialog {
  Q_OBJECT

 public:
  AboutDialog(const QString& sessions_folder, QWidget* parent = nullptr);
  ~AboutDialog() override;

 private:
  std::unique_ptr<Ui::AboutDialog> ui_;
};

}  // namespace hx::gui
