# SPDX-License-Identifier: MIT
# Sessions assembled in one place: recording configurations, replays, incomplete sessions.
hx_module(session
  SOURCES sessions.cpp
  PUBLIC_LINKS hx::record hx::sim)
