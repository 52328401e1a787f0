# SPDX-License-Identifier: MIT
# One Google Benchmark program per hot path; each measures a peer in the same run.
hx_program(hx-bench-kinematics
  SOURCES hand_kinematics_bench.cpp
  LINKS hx::hand hx::inventor benchmark::benchmark)

# The wristband trackers beside AprilTag 3 on the same rendered frames (prints JSON).
find_package(apriltag REQUIRED)
hx_program(hx-bench-tracker
  SOURCES tracker_bench.cpp
  LINKS hx::vision hx::sim apriltag::apriltag apriltag::apriltag-utils nlohmann_json::nlohmann_json)

# A whole simulated session, both methods, against real time.
hx_program(hx-bench-exploration
  SOURCES exploration_bench.cpp
  LINKS hx::sim nlohmann_json::nlohmann_json)

# The window's point set: appending a frame's points in place beside rebuilding it all.
hx_program(hx-bench-cloud-graph
  SOURCES cloud_graph_bench.cpp
  LINKS hx::inventor benchmark::benchmark)

# The superquadric fitter on EMS's stress test beside plain least squares, its refit times,
# and decompositions (a traced mug's strokes come from its scenario).
hx_program(hx-bench-shape-fit
  SOURCES shape_fit_bench.cpp
  LINKS hx::shape hx::sim nlohmann_json::nlohmann_json)
target_include_directories(hx-bench-shape-fit PRIVATE "${PROJECT_SOURCE_DIR}/tests")

# Calibration by touch: a solve of 60 touches, with and without its held-out folds, beside the
# held-pose calibration it starts from.
hx_program(hx-bench-touch-calibration
  SOURCES touch_calibration_bench.cpp
  LINKS hx::calibration hx::sim benchmark::benchmark)
target_include_directories(hx-bench-touch-calibration PRIVATE "${PROJECT_SOURCE_DIR}/tests")

# The touched surface: one contact added at 100 to 500, local processes beside one global
# process; its mean meshed at 32^3 and 64^3.
hx_program(hx-bench-surface
  SOURCES surface_bench.cpp
  LINKS hx::surface benchmark::benchmark)

# Where to touch next: touches to a 5 mm Chamfer distance and to an F-score of 0.9, the guided
# person beside the sweep's fixed pattern (prints JSON).
hx_program(hx-bench-guidance
  SOURCES guidance_bench.cpp
  LINKS hx::sim nlohmann_json::nlohmann_json)

# Recording frames: roi beside full, as a 30 Hz session's share of a core, and the image formats
# (PNG, FFV1, the roi frames' own) on the same band regions and whole images.
hx_program(hx-bench-recording
  SOURCES recording_bench.cpp
  LINKS hx::record hx::sim benchmark::benchmark opencv_videoio)
