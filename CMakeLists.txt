# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(HapticExplorer
  VERSION 0.3.0
  DESCRIPTION "Visually guided haptic exploration: a data glove and a stereo-tracked wristband as a 3D touch scanner"
  LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# GCC 12 at -O2 vectorises only loops it can prove cheap, which leaves the simulator's and the
# segmentation's pixel loops scalar; they are what a simulated session spends its time on.
# (-O3 would do it too, but brings GCC 12's false -Wrestrict warnings on std::string.)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  string(APPEND CMAKE_CXX_FLAGS_RELWITHDEBINFO " -fvect-cost-model=dynamic")
endif()

# Debug information is most of a build tree: every test program links every library with it,
# about 200 MB each. Compressed (zlib, which gdb, addr2line and the sanitizers' symbolizers
# read), a release tree takes a third of the disk; CI's machines do not have much to spare.
add_compile_options(-gz)
add_link_options(-gz)

option(HX_BUILD_GUI "Build the Qt/SoQt application haptic-explorer" ON)
option(HX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HX_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(HX_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; scripts/fuzz)" OFF)
option(HX_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
# Eigen, OpenCV, Qt and Coin headers are most of what a source costs to compile; a unity build
# parses them once a batch. It halves a cold build on 2 cores (docs/platform.md). Precompiled
# headers would do it too, but GCC's are not reproducible, so ccache would miss on every one.
option(HX_UNITY_BUILD "Compile each target's sources in batches, as one translation unit a batch (off: faster rebuilds of one file)" ON)
set(HX_UNITY_BATCH_SIZE 6 CACHE STRING "Sources per translation unit of HX_UNITY_BUILD")
set(HX_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

find_program(HX_CCACHE ccache)
if(HX_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${HX_CCACHE}")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")

# Every dependency is a Debian 12 package found through its CMake config package (Coin
# ships no pkg-config file), or through pkg-config where it has no config package (liblzf).
# scripts/install-deps installs them.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d aruco)
find_package(Coin REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(zstd REQUIRED)  # the frames of roi sessions (src/record/frame_codec.h)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)  # urdfdom's log, where it says why it refuses a file
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZF REQUIRED IMPORTED_TARGET liblzf)
# assimp's CMake package names targets (draco, minizip) that Debian does not ship; pkg-config does not.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
if(HX_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets OpenGL Concurrent Test)
  find_package(SoQt REQUIRED)
endif()

include(cmake/HxModule.cmake)

if(HX_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HX_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  # Coverage for the fuzzer in every library it links.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(src)
add_subdirectory(apps)
if(HX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(HX_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(HX_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
add_subdirectory(packaging)
