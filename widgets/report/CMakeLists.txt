# contourlab_report: reports drawn with QPainter only (Qt GUI, no widgets), so that
# the CLI can write them with an offscreen QGuiApplication (ballbar.pdf) and the
# GUI's File > Export report can add the same pages.
find_package(Qt6 REQUIRED COMPONENTS Gui)
add_library(contourlab_report STATIC ballbar_page.h ballbar_page.cpp)
target_include_directories(contourlab_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(contourlab_report PUBLIC contourlab_core Qt6::Gui)
contourlab_warnings(contourlab_report)
