# Scenario presets and data files ship with the program (installed next to it so
# the GUI's preset menu and the examples' relative file names work after install).
install(DIRECTORY scenarios data tuning DESTINATION ${CMAKE_INSTALL_DATADIR}/contourlab)
add_subdirectory(icons)
add_subdirectory(mime)
