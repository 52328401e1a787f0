# SPDX-License-Identifier: MIT
hx_test(vision_test
  SOURCES stereo_rig_test.cpp band_spec_test.cpp tracking_test.cpp frame_source_test.cpp image_files_test.cpp video_source_test.cpp frame_validator_test.cpp
          calibration_sheet_test.cpp
  LINKS hx::vision hx::sim opencv_imgcodecs opencv_videoio opencv_calib3d opencv_aruco
  LABELS vision)
