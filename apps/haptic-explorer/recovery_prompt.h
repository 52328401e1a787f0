// SPDX-License-Identifier: MIT
/// @file After a crash: asking whether to replay a session that did not end normally.
#pragma once

#include <QString>

#include <filesystem>
#include <optional>

class QWidget;

namespace hx::gui {

/// Asks about each incomplete session of `folder` not dismissed before, until one is chosen
/// to replay. "Do not ask again" and a replayed session are not offered again.
std::optional<QString> askWhichSessionToRecover(QWidget* parent, const std::filesystem::path& folder);

}  // namespace hx::gui
