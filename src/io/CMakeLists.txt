# SPDX-License-Identifier: MIT
# File formats and the helpers that read them with errors that name file and line.
hx_module(io
  SOURCES yaml_file.cpp point_cloud_io.cpp mesh_io.cpp mesh_import.cpp
  PUBLIC_LINKS hx::core yaml-cpp
  PRIVATE_LINKS PkgConfig::LZF PkgConfig::ASSIMP)
