// SPDX-License-Identifier: MIT
/// @file File dialogs that start in the folder last used for the same kind of file.
#pragma once

#include <QString>

class QWidget;

namespace hx::gui {

/// Asks for a file to open; `folder_key` names the setting that remembers its folder
/// (`paths/<kind>`), `default_folder` is used before it is set. Empty when cancelled.
QString chooseFileToOpen(QWidget* parent, const QString& title, const QString& folder_key,
                         const QString& filter, const QString& default_folder = {});
/// Asks for a file to write, as chooseFileToOpen(). The filter chosen is remembered too, and
/// a name without an extension gets the filter's. `chosen_filter`, when given, receives the filter
/// chosen, for filters that differ in more than the extension ("PCD, compressed (*.pcd)").
QString chooseFileToSave(QWidget* parent, const QString& title, const QString& folder_key,
                         const QString& filters, QString* chosen_filter = nullptr);

}  // namespace hx::gui
