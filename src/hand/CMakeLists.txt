# SPDX-License-Identifier: MIT
# The hand model and its kinematics: pure Eigen, no scene graph; URDF through urdfdom.
hx_module(hand
  SOURCES hand_model.cpp kinematics.cpp human_hand.cpp hand_sidecar.cpp urdf_hand.cpp person.cpp inverse_kinematics.cpp retarget.cpp
  PUBLIC_LINKS hx::core hx::io
  PRIVATE_LINKS urdfdom::urdfdom_model console_bridge::console_bridge)
