# SPDX-License-Identifier: MIT
hx_test(explore_test
  SOURCES analysis_test.cpp exploration_session_test.cpp contact_cloud_test.cpp cloud_editor_test.cpp
          live_exploration_test.cpp touch_collector_test.cpp touch_guide_test.cpp touched_surface_test.cpp wrist_pose_source_test.cpp
  LINKS hx::explore hx::sim opencv_videoio
  LABELS explore)
