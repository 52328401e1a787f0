// SPDX-License-Identifier: MIT
#include "recovery_prompt.h"

#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>

#include "session/sessions.h"

namespace hx::gui {

std::optional<QString> askWhichSessionToRecover(QWidget* parent, const std::filesystem::path& folder) {
  QSettings settings;
  QStringList dismissed = settings.value("recovery/dismissed").toStringList();
  for (const session::IncompleteSession& incomplete : session::incompleteSessions(folder)) {
    const QString file = QString::fromStdString(incomplete.file.string());
    if (dismissed.contains(file)) continue;
    const record::SessionInfo& info = incomplete.info;
    QMessageBox box(
        QMessageBox::Question, QObject::tr("Recover a session?"),
        QObject::tr(
            "The session %1 (%2, %3 contacts, %4 s) did not end normally: the window or the machine "
            "stopped while it was recording.\n\nEvery contact it acknowledged is in the file. Replay it "
            "now?")
            .arg(QFileInfo(file).fileName(), QString::fromStdString(info.config.scenario_name))
            .arg(info.contacts)
            .arg(info.duration_s, 0, 'f', 1),
        QMessageBox::NoButton, parent);
    QPushButton* recover = box.addButton(QObject::tr("Replay"), QMessageBox::AcceptRole);
    box.addButton(QObject::tr("Not now"), QMessageBox::RejectRole);
    QPushButton* never = box.addButton(QObject::tr("Do not ask again"), QMessageBox::DestructiveRole);
    box.setObjectName("recovery_prompt");
    box.exec();
    if (box.clickedButton() == recover || box.clickedButton() == never) {
      dismissed.append(file);
      settings.setValue("recovery/dismissed", dismissed);
    }
    if (box.clickedButton() == recover) return file;
  }
  return std::nullopt;
}

}  // namespace hx::gui
