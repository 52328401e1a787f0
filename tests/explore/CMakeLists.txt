# SPDX-License-Identifier: MIT
hx_test(explore_test
  SOURCES analysis_test.cpp exploration_session_test.cpp contact_cloud_test.cpp live_exploration_test.cpp
  LINKS hx::explore
  LABELS explore)
hx_test(explore_targets_test
  SOURCES scenario_targets_test.cpp
  LINKS hx::explore
  LABELS explore)
# Full sessions over several seeds; scripts/test leaves them out of the sanitizer build.
hx_test(paper_figures_test
  SOURCES paper_figures_test.cpp
  LINKS hx::explore
  LABELS explore paper-figures)
