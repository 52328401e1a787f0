# SPDX-License-Identifier: MIT
# GUI tests need an X display; scripts/test runs CTest inside Xvfb. Without a display they
# skip, unless HX_REQUIRE_DISPLAY=1 (set by scripts/test) turns the skip into a failure.
hx_test(gui_test
  SOURCES main_window_test.cpp calibration_wizard_test.cpp live_dialog_test.cpp histogram_widget_test.cpp shape_fitter_test.cpp camera_view_test.cpp coin_render_test.cpp
          touch_routine_panel_test.cpp
          locale_test.cpp
  LINKS hx::gui Qt5::Test
  LABELS gui
  SERIAL)
target_compile_definitions(gui_test PRIVATE HX_GUI_BINARY="$<TARGET_FILE:haptic-explorer>" HX_CLI_BINARY="$<TARGET_FILE:hx>")
add_dependencies(gui_test haptic-explorer hx)
