# SPDX-License-Identifier: MIT
hx_test(sim_test
  SOURCES scenario_test.cpp
  LINKS hx::sim hx::explore
  LABELS sim)
