# Packages: `cmake --build build --target package` (or `cd build && cpack -G DEB`)
# makes a Debian package and a .tar.gz of the installed tree: bin/contourlab,
# bin/contourlab-cli, share/contourlab/{scenarios,data,help}, the .desktop file,
# icons, MIME types, AppStream metainfo, man pages, bash completion and
# share/doc/contourlab/{copyright,changelog.Debian.gz}.
add_subdirectory(docgen)

# Desktop integration (validated by the ctests release.desktop and release.appstream).
if(CONTOURLAB_BUILD_GUI)
  install(FILES contourlab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES io.github.contourlab.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
endif()

# The user guide, read by Help > User guide (widgets/help) and shipped with its
# pictures: share/contourlab/help/user-guide.md and images/.
install(FILES ${PROJECT_SOURCE_DIR}/docs/user-guide.md DESTINATION ${CMAKE_INSTALL_DATADIR}/contourlab/help)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/images/ DESTINATION ${CMAKE_INSTALL_DATADIR}/contourlab/help/images
        FILES_MATCHING PATTERN "*.png")

set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_VERSION "${PROJECT_VERSION}-${CPACK_DEBIAN_PACKAGE_RELEASE}")
# Debian wants the copyright file and a compressed changelog (gzip -9n: no time stamp,
# so the package is reproducible).
set(gen ${PROJECT_BINARY_DIR}/generated/debian)
configure_file(debian/changelog.in ${gen}/changelog @ONLY)
add_custom_command(OUTPUT ${gen}/changelog.Debian.gz
  COMMAND ${CONTOURLAB_GZIP} -9n -c ${gen}/changelog > ${gen}/changelog.Debian.gz
  DEPENDS ${gen}/changelog)
add_custom_target(contourlab-debian-docs ALL DEPENDS ${gen}/changelog.Debian.gz)
install(FILES debian/copyright ${gen}/changelog.Debian.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/contourlab)

set(CPACK_PACKAGE_NAME "contourlab")
set(CPACK_PACKAGE_VENDOR "ContourLab developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "CNC contouring-control lab")
set(CPACK_PACKAGE_DESCRIPTION
    "ContourLab simulates how far a CNC machine's tool leaves the programmed path.
Toolpaths (lines, arcs, splines, NURBS, G-code, DXF), axis dynamics with
friction and backlash, contour-error estimators and contour controllers are
combined and tuned live, with the contour error magnified in XY, polar
(ballbar) and time plots. The presets reproduce published contouring-control
papers. contourlab-cli runs the same engine from scripts: simulations,
studies, captures of real machines, plant identification and ballbar tests.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "ContourLab developers <contourlab@users.noreply.github.com>")
set(CPACK_RESOURCE_FILE_README "${PROJECT_SOURCE_DIR}/README.md")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_SOURCE_GENERATOR "TGZ")
set(CPACK_SOURCE_IGNORE_FILES "/build.*/" "/\\\\.git/" "/\\\\.cache/")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://github.com/contourlab/contourlab")
# Runtime libraries (Qt 6, VTK, QCustomPlot) are found by dpkg-shlibdeps from the
# installed binaries, so the list stays right when a dependency is added. (The SVG
# plugins Qt loads at run time for the window icon come with libqt6svg6, which the
# GUI links anyway.)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "bash-completion")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
set(CPACK_STRIP_FILES ON)  # RelWithDebInfo binaries carry ~90 MB of debug info
include(CPack)
