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

find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
find_program(APPSTREAMCLI appstreamcli)
if(CONTOURLAB_BUILD_GUI)
  add_test(NAME release.version.gui COMMAND contourlab --version)
  set_tests_properties(release.version.gui PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
    PASS_REGULAR_EXPRESSION "(^|\n)ContourLab ${version_re}( \\(git [^)]+\\))?\n$")
  # --help and --version answer without a display (no X server reachable, xcb
  # chosen explicitly): before they aborted in QApplication (issue 16).
  add_test(NAME release.help.gui_without_display COMMAND contourlab --help)
  set_tests_properties(release.help.gui_without_display PROPERTIES LABELS widgets
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;DISPLAY=:4095;WAYLAND_DISPLAY="
    PASS_REGULAR_EXPRESSION "--screenshot <file>.*--capture <file>")
  add_test(NAME release.version.gui_without_display COMMAND contourlab --version)
  set_tests_properties(release.version.gui_without_display PROPERTIES LABELS widgets
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;DISPLAY=:4095;WAYLAND_DISPLAY="
    PASS_REGULAR_EXPRESSION "(^|\n)ContourLab ${version_re}( \\(git [^)]+\\))?\n$")
  add_test(NAME release.man.gui COMMAND ${CMAKE_COMMAND} -DPAGE=${gen}/man/contourlab.1
           -DPROGRAM=$<TARGET_FILE:contourlab> -DKIND=gui -P ${CMAKE_CURRENT_SOURCE_DIR}/check_man.cmake)
  set_tests_properties(release.man.gui PROPERTIES LABELS widgets)
endif()
# The validators on the files as installed (cmake --install into a fresh prefix,
# then desktop-file-validate, appstreamcli validate --no-net, and the MIME types
# through update-mime-database): check_desktop.cmake.
add_test(NAME release.desktop COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
         -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix -DGUI=${CONTOURLAB_BUILD_GUI}
         -DDESKTOP_FILE_VALIDATE=${DESKTOP_FILE_VALIDATE} -DAPPSTREAMCLI=${APPSTREAMCLI}
         -DSRC=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_desktop.cmake)
set_tests_properties(release.desktop PROPERTIES LABELS cli)
