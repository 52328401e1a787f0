# SPDX-License-Identifier: MIT
# Everything that touches Coin3D: reading and writing Inventor files and building the
# scene graphs that the GUI draws. No Qt here, so the CLI can use it headless.
hx_module(inventor
  SOURCES coin.cpp sb_convert.cpp unlit_lines.cpp world_scene.cpp hand_graph.cpp hand_in_world.cpp band_graph.cpp
          cloud_graph.cpp ellipsoid_graph.cpp guidance_graph.cpp model_mesh.cpp shape_graph.cpp sheet_graph.cpp urdf_graph.cpp
  PUBLIC_LINKS hx::core hx::hand hx::vision Coin::Coin)
