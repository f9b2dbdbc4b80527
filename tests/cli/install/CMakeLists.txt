# `cmake --install` into a fresh prefix, then the installed CLI runs an installed
# example whose G-code file is named relative to the scenario (share/contourlab).
add_test(NAME cli.install.tree
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
          -DGUI=${CONTOURLAB_BUILD_GUI} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(cli.install.tree PROPERTIES LABELS cli)
