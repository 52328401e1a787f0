# SPDX-License-Identifier: MIT
hx_test(io_test
  SOURCES yaml_file_test.cpp point_cloud_io_test.cpp mesh_import_test.cpp
  LINKS hx::io
  LABELS io)
