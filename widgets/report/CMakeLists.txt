# contourlab_report: reports drawn with QPainter only (Qt GUI, no widgets), so that
# the CLI can write them with an offscreen QGuiApplication (ballbar.pdf) and the
# GUI's File > Export report can add the same pages.
find_package(Qt6 REQUIRED COMPONENTS Gui)
add_library(contourlab_report STATIC ballbar_page.h ballbar_page.cpp)
target_include_directories(contourlab_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(contourlab_report PUBLIC contourlab_core Qt6::Gui)
contourlab_warnings(contourlab_report)

# The ballbar.pdf writer as a module for contourlab-cli (loaded with dlopen only when
# `ballbar` writes its PDF, so no other command loads Qt). Built next to the CLI in
# the build tree; installed in LIBDIR/contourlab, which the CLI finds from its own
# place (BINDIR/../LIBDIR/contourlab), so a relocated install works too.
add_library(contourlab_ballbar_pdf MODULE ballbar_pdf_plugin.h ballbar_pdf_plugin.cpp)
target_link_libraries(contourlab_ballbar_pdf PRIVATE contourlab_report)
set_target_properties(contourlab_ballbar_pdf PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app/cli)
contourlab_warnings(contourlab_ballbar_pdf)
install(TARGETS contourlab_ballbar_pdf LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/contourlab)
