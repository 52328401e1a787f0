# SPDX-License-Identifier: MIT
# The command-line tool. It never links Qt.
hx_program(hx
  SOURCES main.cpp command_support.cpp hand_commands.cpp glove_commands.cpp vision_commands.cpp explore_commands.cpp shape_commands.cpp retarget_command.cpp exploration_report.cpp
  LINKS hx::core hx::hand hx::glove hx::vision hx::sim hx::explore hx::shape hx::record hx::session hx::inventor opencv_imgcodecs CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS hx RUNTIME DESTINATION bin)
