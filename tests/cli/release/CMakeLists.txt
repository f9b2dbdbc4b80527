# Release manners (issue 16): --version, man pages, bash completion, desktop and
# AppStream validators. The install and package checks live in tests/cli/install.
set(gen ${PROJECT_BINARY_DIR}/generated)
string(REPLACE "." "\\." version_re "${PROJECT_VERSION}")

add_test(NAME release.version.cli COMMAND contourlab-cli --version)
set_tests_properties(release.version.cli PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "^contourlab-cli ${version_re}( \\(git [^)]+\\))?\n$")

add_test(NAME release.man.cli COMMAND ${CMAKE_COMMAND} -DPAGE=${gen}/man/contourlab-cli.1
         -DPROGRAM=$<TARGET_FILE:contourlab-cli> -DKIND=cli -P ${CMAKE_CURRENT_SOURCE_DIR}/check_man.cmake)
set_tests_properties(release.man.cli PROPERTIES LABELS cli)

find_program(BASH bash)
add_test(NAME release.completion COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_completion.sh
         ${gen}/completion/contourlab-cli $<TARGET_FILE:contourlab-cli>)
set_tests_properties(release.completion PROPERTIES LABELS cli)

if(CONTOURLAB_BUILD_GUI)
  add_test(NAME release.version.gui COMMAND contourlab --version)
  set_tests_properties(release.version.gui PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
    PASS_REGULAR_EXPRESSION "(^|\n)ContourLab ${version_re}( \\(git [^)]+\\))?\n$")
  add_test(NAME release.man.gui COMMAND ${CMAKE_COMMAND} -DPAGE=${gen}/man/contourlab.1
           -DPROGRAM=$<TARGET_FILE:contourlab> -DKIND=gui -P ${CMAKE_CURRENT_SOURCE_DIR}/check_man.cmake)
  set_tests_properties(release.man.gui PROPERTIES LABELS widgets)
endif()
