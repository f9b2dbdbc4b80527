# `cmake --install` into a fresh prefix, then the installed programs run from there:
# cli.install.tree the CLI (an example whose G-code file is named relative to the
# scenario, and --version); cli.install.gui also the GUI on installed presets,
# under X (label display: packaging/test.sh runs it under xvfb-run).
set(args -DBUILD=${PROJECT_BINARY_DIR} -DGUI=${CONTOURLAB_BUILD_GUI} -DVERSION=${PROJECT_VERSION})
add_test(NAME cli.install.tree
  COMMAND ${CMAKE_COMMAND} ${args} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(cli.install.tree PROPERTIES LABELS cli)
if(CONTOURLAB_BUILD_GUI)
  add_test(NAME cli.install.gui
    COMMAND ${CMAKE_COMMAND} ${args} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix-gui -DRUN_GUI=ON
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
  set_tests_properties(cli.install.gui PROPERTIES LABELS display TIMEOUT 400)
endif()
