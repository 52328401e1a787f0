# SPDX-License-Identifier: MIT
# The fingertip links of five-finger-robot.urdf: each is the centre of its finger's pad, where
# the contact sensor sits.
fingertips: {thumb: th_tip, index: ff_tip, middle: mf_tip, ring: rf_tip, little: lf_tip}
