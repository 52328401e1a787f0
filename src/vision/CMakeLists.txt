# SPDX-License-Identifier: MIT
# Stereo vision: the wristband, the camera rig, segmentation, initialization and tracking.
hx_module(vision
  SOURCES band_spec.cpp stereo_rig.cpp segmentation.cpp markers.cpp band_initialization.cpp band_tracker.cpp frame_validator.cpp
          colour_learning.cpp
          frame_source.cpp image_files.cpp band_template.cpp stereo_calibration.cpp
          calibration_sheet.cpp
  PUBLIC_LINKS hx::core hx::io opencv_core opencv_imgproc
  PRIVATE_LINKS opencv_imgcodecs opencv_videoio opencv_calib3d opencv_aruco)
