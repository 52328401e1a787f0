# SPDX-License-Identifier: MIT
# The command-line contracts, run against the real hx binary.
hx_test(cli_test
  SOURCES hx_cli_test.cpp
  LINKS hx::glove hx::io nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(cli_test PRIVATE HX_CLI_BINARY="$<TARGET_FILE:hx>")
add_dependencies(cli_test hx)

# Recorded sessions through the binary: kill -9, a full disk, info and replay.
hx_test(session_cli_test
  SOURCES session_cli_test.cpp
  LINKS hx::record nlohmann_json::nlohmann_json
  LABELS cli record)
target_compile_definitions(session_cli_test PRIVATE HX_CLI_BINARY="$<TARGET_FILE:hx>")
add_dependencies(session_cli_test hx)

# hx stereo calibrate on OpenCV's own photographs (opencv-doc), named as shipped.
hx_test(stereo_photos_test
  SOURCES stereo_photos_test.cpp
  LINKS hx::vision opencv_calib3d opencv_imgcodecs opencv_imgproc
  LABELS cli vision)
target_compile_definitions(stereo_photos_test PRIVATE HX_CLI_BINARY="$<TARGET_FILE:hx>")
add_dependencies(stereo_photos_test hx)

# hx fit: the JSON contract, the shapes recovered, the surfaces written.
hx_test(fit_command_test
  SOURCES fit_command_test.cpp
  LINKS hx::io hx::shape hx::inventor nlohmann_json::nlohmann_json
  LABELS cli shape)
target_compile_definitions(fit_command_test PRIVATE HX_CLI_BINARY="$<TARGET_FILE:hx>")
add_dependencies(fit_command_test hx)
