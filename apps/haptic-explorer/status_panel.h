// SPDX-License-Identifier: MIT
/// @file The session's status at a glance: the sources and their rates, the contacts, the
/// rejected contacts and why, the session time and the recording.
#pragma once

#include <QLabel>
#include <QWidget>

#include <map>

namespace hx::explore {
class ContactCloud;
}

namespace hx::gui {

class ExplorationRunner;

class StatusPanel : public QWidget {
  Q_OBJECT

 public:
  explicit StatusPanel(QWidget* parent = nullptr);
  /// What `runner` runs (or ran), and the cloud shown; `source` says where the cloud came from.
  void show(const ExplorationRunner& runner, const explore::ContactCloud& cloud, const QString& source);
  /// The text of one row (source, glove, cameras, tracker, contacts, rejected, time,
  /// recording), for tests.
  QString row(const QString& key) const;

 private:
  void set(const QString& key, const QString& text);
  std::map<QString, QLabel*> rows_;
};

}  // namespace hx::gui
