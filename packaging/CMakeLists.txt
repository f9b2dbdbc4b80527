# Packages: `cmake --build build --target package` (or `cd build && cpack -G DEB`)
# makes a Debian package and a .tar.gz of the installed tree: bin/contourlab,
# bin/contourlab-cli, share/contourlab/{scenarios,data}, the .desktop file, icon
# and AppStream metainfo.
add_subdirectory(docgen)

# Desktop integration (validated by the ctest release.desktop).
if(CONTOURLAB_BUILD_GUI)
  install(FILES contourlab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES io.github.contourlab.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
endif()

# The user guide, read by Help > User guide (widgets/help) and shipped with its
# pictures: share/contourlab/help/user-guide.md and images/.
install(FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md DESTINATION ${CMAKE_INSTALL_DATADIR}/contourlab/help)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/images/ DESTINATION ${CMAKE_INSTALL_DATADIR}/contourlab/help/images
        FILES_MATCHING PATTERN "*.png")

set(CPACK_PACKAGE_NAME "contourlab")
set(CPACK_PACKAGE_VENDOR "ContourLab developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "CNC contouring-control lab: toolpaths, axis dynamics, contour-error models and controllers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "ContourLab developers <contourlab@users.noreply.github.com>")
set(CPACK_RESOURCE_FILE_README "${PROJECT_SOURCE_DIR}/README.md")
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_SOURCE_GENERATOR "TGZ")
set(CPACK_SOURCE_IGNORE_FILES "/build.*/" "/\\\\.git/" "/\\\\.cache/")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
# Runtime libraries (Qt 6, VTK, QCustomPlot) are found by dpkg-shlibdeps from the
# installed binaries, so the list stays right when a dependency is added.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # RelWithDebInfo binaries carry ~90 MB of debug info
include(CPack)
