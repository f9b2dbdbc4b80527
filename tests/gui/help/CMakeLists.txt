# Help in the window (widgets/help): the guide's headings carry the sections the
# program opens, each dock's "?" opens the guide at its section, Help > User guide
# and About (version, licences). Offscreen, label "widgets".
if(NOT TARGET contourlab_widgets)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
add_executable(test_help test_help.cpp ${PROJECT_SOURCE_DIR}/tests/widgets/widget_test_main.cpp)
target_link_libraries(test_help PRIVATE contourlab_widgets contourlab_help Qt6::Test GTest::gtest)
target_compile_definitions(test_help PRIVATE CONTOURLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CONTOURLAB_PROJECT_VERSION="${PROJECT_VERSION}")
contourlab_warnings(test_help)
gtest_discover_tests(test_help DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen;CONTOURLAB_GUIDE=${PROJECT_SOURCE_DIR}/docs/user-guide.md")
