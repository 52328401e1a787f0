# SPDX-License-Identifier: MIT
configure_file(version.h.in "${PROJECT_BINARY_DIR}/generated/core/version.h" @ONLY)
hx_module(core
  SOURCES error.cpp transform.cpp clock.cpp atomic_file.cpp data_paths.cpp method.cpp number_text.cpp
          line_reader.cpp
  PUBLIC_LINKS Eigen3::Eigen)
target_compile_definitions(hx_core PRIVATE
  HX_INSTALLED_MODELS_DIR="${CMAKE_INSTALL_PREFIX}/share/haptic-explorer/models"
  HX_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
