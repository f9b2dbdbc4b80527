# Release manners (issue 16): --version, man pages, bash completion, desktop and
# AppStream validators. The install and package checks live in tests/cli/install.
set(gen ${PROJECT_BINARY_DIR}/generated)
string(REPLACE "." "\\." version_re "${PROJECT_VERSION}")

add_test(NAME release.version.cli COMMAND contourlab-cli --version)
set_tests_properties(release.version.cli PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "^contourlab-cli ${version_re}( \\(git [^)]+\\))?\n$")

if(CONTOURLAB_BUILD_GUI)
  add_test(NAME release.version.gui COMMAND contourlab --version)
  set_tests_properties(release.version.gui PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
    PASS_REGULAR_EXPRESSION "(^|\n)ContourLab ${version_re}( \\(git [^)]+\\))?\n$")
endif()
