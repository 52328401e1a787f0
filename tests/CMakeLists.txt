# SPDX-License-Identifier: MIT
include(GoogleTest)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(shape)
add_subdirectory(surface)
add_subdirectory(hand)
add_subdirectory(glove)
add_subdirectory(calibration)
add_subdirectory(vision)
add_subdirectory(sim)
add_subdirectory(explore)
add_subdirectory(record)
add_subdirectory(session)
add_subdirectory(inventor)
add_subdirectory(cli)
if(HX_BUILD_GUI)
  add_subdirectory(gui)
endif()

# The labels that scripts/test selects by are on the tests they name.
add_test(NAME TestLabels.EveryLabelNamedIsOnItsTests
         COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCTEST=${CMAKE_CTEST_COMMAND} -P "${CMAKE_CURRENT_SOURCE_DIR}/check_labels.cmake")
