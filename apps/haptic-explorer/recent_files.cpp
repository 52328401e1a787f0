// SPDX-License-Identifier: MIT
#include "recent_files.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace hx::gui {

namespace {
const char* const kKey = "recent/files";
}

RecentFiles::RecentFiles(QMenu* menu, std::function<void(const QString& file)> open)
    : QObject(menu), menu_(menu), open_(std::move(open)) {
  rebuild();
}

void RecentFiles::add(const QString& file) {
  QSettings settings;
  QStringList recent = settings.value(kKey).toStringList();
  const QString absolute = QFileInfo(file).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kMaxFiles) recent.removeLast();
  settings.setValue(kKey, recent);
  rebuild();
}

void RecentFiles::rebuild() {
  menu_->clear();
  const QStringList recent = QSettings().value(kKey).toStringList();
  for (const QString& file : recent) {
    menu_->addAction(QFileInfo(file).fileName(), this, [this, file] { open_(file); })->setToolTip(file);
  }
  menu_->setEnabled(!recent.isEmpty());
}

}  // namespace hx::gui
