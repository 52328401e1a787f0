# SPDX-License-Identifier: MIT
# The operator's window. hx_gui holds everything but main(), so GUI tests drive the same
# window the user sees.

hx_module(gui
  SOURCES main_window.cpp session_choices.cpp cloud_inspector.cpp inspect_tool.cpp file_dialogs.cpp recent_files.cpp recovery_prompt.cpp
          about_dialog.cpp exploration_runner.cpp camera_view.cpp status_panel.cpp analysis_panel.cpp
          histogram_widget.cpp hand_calibration_dialog.cpp touch_routine_panel.cpp calibration_wizard.cpp live_dialog.cpp window_capture.cpp soqt_setup.cpp shape_fitter.cpp
          "${PROJECT_SOURCE_DIR}/resources/haptic-explorer.qrc"
  PUBLIC_LINKS hx::core hx::inventor hx::explore hx::sim hx::record hx::session Qt5::Widgets Qt5::OpenGL Qt5::Concurrent SoQt::SoQt)
target_include_directories(hx_gui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# The static layouts are Qt Designer forms in ui/ (AUTOUIC finds ui_<form>.h there).
set_target_properties(hx_gui PROPERTIES AUTOMOC ON AUTORCC ON AUTOUIC ON
                                        AUTOUIC_SEARCH_PATHS "${PROJECT_SOURCE_DIR}/ui")

hx_program(haptic-explorer
  SOURCES main.cpp
  LINKS hx::gui)
install(TARGETS haptic-explorer RUNTIME DESTINATION bin)
