# SPDX-License-Identifier: MIT
hx_test(record_test
  SOURCES frame_codec_test.cpp session_file_test.cpp
  LINKS hx::record hx::sim SQLite::SQLite3
  LABELS record)
