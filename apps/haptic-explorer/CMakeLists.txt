# SPDX-License-Identifier: MIT
# The operator's window. hx_gui holds everything but main(), so GUI tests drive the same
# window the user sees.

hx_module(gui
  SOURCES main_window.cpp exploration_runner.cpp camera_view.cpp status_panel.cpp analysis_panel.cpp
          histogram_widget.cpp cloud_colours.cpp calibration_wizard.cpp live_dialog.cpp window_capture.cpp soqt_setup.cpp
          "${PROJECT_SOURCE_DIR}/resources/haptic-explorer.qrc"
  PUBLIC_LINKS hx::core hx::inventor hx::explore hx::sim hx::record hx::session Qt5::Widgets Qt5::OpenGL SoQt::SoQt)
target_include_directories(hx_gui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(hx_gui PROPERTIES AUTOMOC ON AUTORCC ON)

hx_program(haptic-explorer
  SOURCES main.cpp
  LINKS hx::gui)
install(TARGETS haptic-explorer RUNTIME DESTINATION bin)
