// SPDX-License-Identifier: MIT
#include "about_dialog.h"

#include <Inventor/SoDB.h>

#include "core/version.h"
#include "ui_about_dialog.h"

namespace hx::gui {

AboutDialog::AboutDialog(const QString& sessions_folder, QWidget* parent)
    : QDialog(parent), ui_(std::make_unique<Ui::AboutDialog>()) {
  ui_->setupUi(this);
  ui_->title->setText(QString("<h3>%1 %2</h3>").arg(kProjectName, kVersion));
  ui_->sessions_folder->setText(tr("Sessions are recorded in %1.").arg(sessions_folder));
  ui_->built_with->setText(tr("Built with Qt %1 and %2.").arg(qVersion(), SoDB::getVersion()));
}

AboutDialog::~AboutDialog() = default;

}  // namespace hx::gui
