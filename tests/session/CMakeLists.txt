# SPDX-License-Identifier: MIT
hx_test(session_test
  SOURCES sessions_test.cpp
  LINKS hx::session
  LABELS session)
