# contourlab: the Qt 6 desktop application (issue 7). main.cpp only wires the
# window (widgets/window) to the command line.
add_executable(contourlab main.cpp)
target_link_libraries(contourlab PRIVATE contourlab_widgets contourlab_version)
contourlab_warnings(contourlab)
install(TARGETS contourlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The .desktop file, metainfo, icons and MIME types are installed by packaging/ and
# resources/.
