# SPDX-License-Identifier: MIT
# The data glove: profiles, validation of samples, calibration, sources (simulated, recorded,
# serial).
hx_module(glove
  SOURCES glove_profile.cpp sample_validator.cpp calibration.cpp simulated_glove.cpp glove_source.cpp encoders.cpp
          csv_glove.cpp byte_stream.cpp glove_protocols.cpp
  PUBLIC_LINKS hx::core hx::io hx::hand)
