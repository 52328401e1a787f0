# SPDX-License-Identifier: MIT
hx_test(calibration_test
  SOURCES touch_calibration_test.cpp hand_calibration_file_test.cpp
  LINKS hx::calibration hx::sim
  LABELS calibration)
