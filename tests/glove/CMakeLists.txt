# SPDX-License-Identifier: MIT
hx_test(glove_test
  SOURCES glove_profile_test.cpp sample_validator_test.cpp calibration_test.cpp simulated_glove_test.cpp
          glove_sources_test.cpp encoders_test.cpp
  LINKS hx::glove hx::sim
  LABELS glove)
