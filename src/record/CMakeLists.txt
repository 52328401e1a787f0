# SPDX-License-Identifier: MIT
# Session files: recording an exploration crash-safely (SQLite, WAL) and playing it back.
hx_module(record
  SOURCES frame_codec.cpp session_file.cpp
  PUBLIC_LINKS hx::explore
  PRIVATE_LINKS SQLite::SQLite3 opencv_imgcodecs zstd::libzstd_shared)
