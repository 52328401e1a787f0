// SPDX-License-Identifier: MIT
// A good file's text with one piece replaced: how the tests make a file bad in one place.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace hx::testing {

/// `text` with its first `from` replaced by `to`; a test failure, and the text unchanged,
/// when `from` is not in it.
inline std::string replacedText(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in:\n" << text;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace hx::testing
