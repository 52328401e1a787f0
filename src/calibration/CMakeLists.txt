# SPDX-License-Identifier: MIT
# Calibration by touch: the glove, the band offset and the bones from fingertip contacts with
# known geometry, by robust nonlinear least squares (Ceres).
find_package(Ceres REQUIRED)
hx_module(calibration
  SOURCES touch_calibration.cpp hand_calibration_file.cpp
  PUBLIC_LINKS hx::core hx::io hx::hand hx::glove
  PRIVATE_LINKS Ceres::ceres)
