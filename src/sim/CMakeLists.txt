# SPDX-License-Identifier: MIT
# The simulator: scenarios, the operator, glove poses, synthetic stereo frames, and the
# simulated exploration that feeds them to the exploration pipeline.
hx_module(sim
  SOURCES pose_hold.cpp stereo_renderer.cpp chessboard.cpp scenario.cpp operator.cpp simulated_exploration.cpp table_object.cpp error_budget.cpp
          touch_routine.cpp surface_walk.cpp
  PUBLIC_LINKS hx::core hx::hand hx::glove hx::calibration hx::vision hx::explore hx::shape hx::inventor opencv_imgproc)
