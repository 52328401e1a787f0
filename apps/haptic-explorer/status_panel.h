// SPDX-License-Identifier: MIT
/// @file The session's status at a glance: the sources and their rates, the contacts, the
/// rejected contacts and why, the session time and the recording.
#pragma once

#include <QLabel>
#include <QWidget>

#include <map>
#include <memory>

namespace Ui {
class StatusPanel;
}

namespace hx::explore {
class ContactCloud;
}

namespace hx::gui {

class ExplorationRunner;

class StatusPanel : public QWidget {
  Q_OBJECT

 public:
  explicit StatusPanel(QWidget* parent = nullptr);
  ~StatusPanel() override;
  /// What `runner` runs (or ran), and the cloud shown; `source` says where the cloud came from.
  void show(const ExplorationRunner& runner, const explore::ContactCloud& cloud, const QString& source);

 private:
  void set(const QString& key, const QString& text);
  std::unique_ptr<Ui::StatusPanel> ui_;  // ui/status_panel.ui
  std::map<QString, QLabel*> rows_;      // by key: the labels status_<key> of the form
};

}  // namespace hx::gui
