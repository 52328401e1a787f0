// SPDX-License-Identifier: MIT
/// @file File > Open Recent: the last files opened, remembered between starts.
#pragma once

#include <QObject>
#include <QString>

#include <functional>

class QMenu;

namespace hx::gui {

class RecentFiles : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMaxFiles = 8;
  /// Fills `menu`; choosing an entry calls `open` with its file.
  RecentFiles(QMenu* menu, std::function<void(const QString& file)> open);
  /// Puts `file` first (once), dropping the oldest beyond kMaxFiles.
  void add(const QString& file);

 private:
  void rebuild();

  QMenu* menu_;
  std::function<void(const QString&)> open_;
};

}  // namespace hx::gui
