# SPDX-License-Identifier: MIT
hx_test(sim_test
  SOURCES scenario_test.cpp simulated_exploration_test.cpp operator_test.cpp robot_exploration_test.cpp
  LINKS hx::sim
  LABELS sim)
hx_test(sim_targets_test
  SOURCES scenario_targets_test.cpp error_budget_test.cpp
  LINKS hx::sim
  LABELS sim)
# Full sessions over several seeds; scripts/test leaves them out of the sanitizer build.
hx_test(paper_figures_test
  SOURCES paper_figures_test.cpp
  LINKS hx::sim
  LABELS sim paper-figures)
# Whole shipped sessions, minutes long; scripts/test leaves them out of the sanitizer build.
hx_test(whole_session_test
  SOURCES whole_session_test.cpp
  LINKS hx::sim
  LABELS sim whole-sessions)
# Real 3D objects (inventor-data) on the table, and their decomposition into superquadrics.
hx_test(table_object_test
  SOURCES table_object_test.cpp
  LINKS hx::sim
  LABELS sim shape)
