# contourlab: the Qt 6 desktop application (issue 7). main.cpp only wires the
# window (widgets/window) to the command line.
add_executable(contourlab main.cpp)
target_link_libraries(contourlab PRIVATE contourlab_widgets contourlab_version)
contourlab_warnings(contourlab)
install(TARGETS contourlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/packaging/contourlab.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/io.github.contourlab.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/contourlab.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
