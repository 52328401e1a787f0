// SPDX-License-Identifier: MIT
/// @file The two ways of doing each step of an exploration: the paper's (its calibration from
/// two poses, its tracker, its fusion) and ours. One type for the glove calibration, the
/// tracker and the session alike, named only where text is read or written.
#pragma once

#include <string>

namespace hx {

enum class Method { kPaper, kBest };

/// "paper" or "best".
const char* methodName(Method method);
/// @throws std::invalid_argument for anything but "paper" or "best".
Method methodFromName(const std::string& name);

}  // namespace hx
