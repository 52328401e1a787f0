// SPDX-License-Identifier: MIT
// What the GUI tests share: an X display or a clear skip, and the one QApplication.
#pragma once

#include <QApplication>
#include <gtest/gtest.h>

#include <cstdlib>

namespace hx::testing {

inline bool haveDisplay() { return std::getenv("DISPLAY") != nullptr && *std::getenv("DISPLAY") != '\0'; }

/// The process's QApplication, made on first use.
inline QApplication& application() {
  static int argc = 1;
  static char name[] = "gui_test";
  static char* argv[] = {name, nullptr};
  static QApplication* app = new QApplication(argc, argv);
  return *app;
}

}  // namespace hx::testing

/// Skips a GUI test without an X display, or fails it when HX_REQUIRE_DISPLAY is set (as
/// scripts/test sets it): under Xvfb a missing display is a broken setup, not a skip.
#define REQUIRE_DISPLAY()                                                                   \
  do {                                                                                      \
    if (!::hx::testing::haveDisplay()) {                                                    \
      if (std::getenv("HX_REQUIRE_DISPLAY") != nullptr) FAIL() << "no X display (DISPLAY)"; \
      GTEST_SKIP() << "no X display; run under Xvfb (scripts/test does)";                   \
    }                                                                                       \
  } while (false)
