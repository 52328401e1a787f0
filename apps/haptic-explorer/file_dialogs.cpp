// SPDX-License-Identifier: MIT
#include "file_dialogs.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>

namespace hx::gui {

QString chooseFileToOpen(QWidget* parent, const QString& title, const QString& folder_key,
                         const QString& filter, const QString& default_folder) {
  QSettings settings;
  QString file = QFileDialog::getOpenFileName(parent, title,
                                              settings.value(folder_key, default_folder).toString(), filter);
  if (!file.isEmpty()) settings.setValue(folder_key, QFileInfo(file).absolutePath());
  return file;
}

QString chooseFileToSave(QWidget* parent, const QString& title, const QString& folder_key,
                         const QString& filters, QString* chosen_filter) {
  QSettings settings;
  const QString filter_key = folder_key + "_filter";
  QString filter = settings.value(filter_key, filters.section(";;", 0, 0)).toString();
  QString file =
      QFileDialog::getSaveFileName(parent, title, settings.value(folder_key).toString(), filters, &filter);
  if (file.isEmpty()) return file;
  settings.setValue(folder_key, QFileInfo(file).absolutePath());
  settings.setValue(filter_key, filter);
  if (chosen_filter != nullptr) *chosen_filter = filter;
  // "PLY (*.ply)" -> ".ply"
  if (QFileInfo(file).suffix().isEmpty()) file += "." + filter.section('.', 1).section(')', 0, 0);
  return file;
}

}  // namespace hx::gui
