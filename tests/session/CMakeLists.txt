# SPDX-License-Identifier: MIT
hx_test(session_test
  SOURCES sessions_test.cpp
  LINKS hx::session nlohmann_json::nlohmann_json
  LABELS session)
# The live touch routine is also run from the terminal, through the hx binary.
target_compile_definitions(session_test PRIVATE HX_CLI_BINARY="$<TARGET_FILE:hx>")
add_dependencies(session_test hx)
