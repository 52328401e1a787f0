// SPDX-License-Identifier: MIT
/// @file report.json, written from an exploration's summary: the keys scripts read, in the
/// order they have always had; a value that is not known is null.
#pragma once

#include <nlohmann/json.hpp>

#include "explore/exploration_summary.h"

namespace hx::cli {

nlohmann::ordered_json reportJson(const explore::ExplorationSummary& summary);

}  // namespace hx::cli
