# SPDX-License-Identifier: MIT
# libFuzzer targets, one per file reader, built with clang, ASan and UBSan (scripts/fuzz).
# Their seed corpora are in fuzz/corpus/<reader>/; every crash found becomes a file there.
set(HX_FUZZ_READERS ply pcd scenario band-spec calibration-sheet stereo-calibration ros-camera-info glove-profile glove-calibration
    hand-calibration hand-sidecar session inventor image-list)
foreach(reader IN LISTS HX_FUZZ_READERS)
  add_executable(fuzz-${reader} readers_fuzz.cpp)
  target_compile_definitions(fuzz-${reader} PRIVATE HX_FUZZ_READER="${reader}")
  target_link_libraries(fuzz-${reader} PRIVATE hx::io hx::calibration hx::glove hx::hand hx::sim hx::vision hx::record hx::inventor)
  target_link_options(fuzz-${reader} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz-${reader} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
  hx_apply_common_options(fuzz-${reader})
endforeach()
