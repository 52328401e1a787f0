# SPDX-License-Identifier: MIT
hx_test(inventor_test
  SOURCES coin_test.cpp world_scene_test.cpp hand_graph_test.cpp band_graph_test.cpp cloud_graph_test.cpp hand_in_world_test.cpp urdf_graph_test.cpp
  LINKS hx::inventor
  LABELS inventor)
