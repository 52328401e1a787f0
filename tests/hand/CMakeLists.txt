# SPDX-License-Identifier: MIT
hx_test(hand_test
  SOURCES hand_model_test.cpp kinematics_test.cpp human_hand_test.cpp urdf_hand_test.cpp person_test.cpp retarget_test.cpp
  LINKS hx::hand
  LABELS hand)
