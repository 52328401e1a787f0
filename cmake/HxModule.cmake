# SPDX-License-Identifier: MIT
# One helper makes every library, program and test of the project, so that they all
# share one set of warnings, sanitizer flags and include roots.

set(HX_SOURCE_ROOT "${PROJECT_SOURCE_DIR}/src")

function(hx_apply_common_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(HX_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${HX_UNITY_BATCH_SIZE})
  endif()
  if(HX_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(HX_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${HX_SANITIZE} -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC 12 reports false maybe-uninitialized warnings in libstdc++ (std::regex,
      # std::function) under ASan.
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
    target_link_options(${target} PRIVATE -fsanitize=${HX_SANITIZE})
    if(HX_SANITIZE MATCHES "address")
      # Under AddressSanitizer Eigen stops trusting malloc's 16-byte alignment and pads its own
      # allocations, while Debian's prebuilt Ceres (built without it) does not. Their inline
      # allocate and free then pair across the two (a heap-buffer-overflow in Eigen's aligned
      # free). AddressSanitizer's malloc is 16-byte aligned on x86-64, which Ceres relies on too.
      target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
    endif()
  endif()
endfunction()

# hx_module(NAME SOURCES ... [PUBLIC_LINKS ...] [PRIVATE_LINKS ...])
# Makes the static library hx_<NAME> with the alias hx::<NAME>. Its headers are included
# as "<NAME>/file.h" from src/.
function(hx_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINKS;PRIVATE_LINKS" ${ARGN})
  add_library(hx_${name} STATIC ${ARG_SOURCES})
  add_library(hx::${name} ALIAS hx_${name})
  target_include_directories(hx_${name} PUBLIC "${HX_SOURCE_ROOT}" "${PROJECT_BINARY_DIR}/generated")
  target_link_libraries(hx_${name} PUBLIC ${ARG_PUBLIC_LINKS} PRIVATE ${ARG_PRIVATE_LINKS})
  set_target_properties(hx_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  hx_apply_common_options(hx_${name})
endfunction()

# hx_program(NAME SOURCES ... LINKS ...): an executable in <build>/bin.
function(hx_program name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINKS})
  hx_apply_common_options(${name})
endfunction()

# hx_test(NAME SOURCES ... LINKS ... [LABELS ...] [SERIAL]): a GoogleTest program
# registered with CTest test by test. Tests find the repository's data through
# HX_SOURCE_DIR. SERIAL tests run alone (GUI tests share one X screen).
function(hx_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LINKS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINKS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${name} PRIVATE HX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             HX_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  hx_apply_common_options(${name})
  set(serial OFF)
  if(ARG_SERIAL)
    set(serial ON)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL ${serial})
  # The labels are set after discovery, from the list of tests it leaves in ${name}_TESTS:
  # gtest_discover_tests splits its PROPERTIES into words, so a list of labels given there
  # sets only the first one (tests/check_labels.cmake checks that every label is on its tests).
  if(ARG_LABELS)
    set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
    file(WRITE "${labels_file}"
         "if(DEFINED ${name}_TESTS)\n"
         "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\n"
         "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
  endif()
endfunction()
