# SPDX-License-Identifier: MIT
# Exploration sessions: fusing glove and tracker into contact points, their analysis, and the
# simulated exploration that drives the same session from the simulator.
hx_module(explore
  SOURCES exploration.cpp exploration_pipeline.cpp exploration_summary.cpp exploration_session.cpp analysis.cpp
          cloud_plot.cpp contact_cloud.cpp cloud_colours.cpp cloud_editor.cpp live_exploration.cpp
          surface_progress.cpp touch_collector.cpp touch_guide.cpp touched_surface.cpp wrist_pose_source.cpp
  PUBLIC_LINKS hx::core hx::io hx::shape hx::surface hx::hand hx::glove hx::calibration hx::vision nlohmann_json::nlohmann_json
  PRIVATE_LINKS opencv_imgcodecs)
