# SPDX-License-Identifier: MIT
# Desktop integration and a Debian package: cpack -G DEB in a build tree.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/models/" DESTINATION share/haptic-explorer/models)
if(HX_BUILD_GUI)
  install(FILES haptic-explorer.desktop DESTINATION share/applications)
  install(FILES io.github.haptic_explorer.metainfo.xml DESTINATION share/metainfo)
  install(FILES "${PROJECT_SOURCE_DIR}/resources/icons/haptic-explorer.svg"
          DESTINATION share/icons/hicolor/scalable/apps)
endif()

set(CPACK_PACKAGE_NAME haptic-explorer)
set(CPACK_PACKAGE_VENDOR "Haptic Explorer developers")
# Debian requires a Maintainer; the project has no public address or home page yet, so the
# package names who made it and leaves out Homepage.
set(CPACK_PACKAGE_CONTACT "Haptic Explorer developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Stripped programs, as Debian ships them; their debug information goes into a separate
# haptic-explorer-dbgsym .ddeb beside the package.
set(CPACK_DEBIAN_DEBUGINFO_PACKAGE ON)
include(CPack)
