# Widget tests (issue 7): run with QT_QPA_PLATFORM=offscreen (set by the test
# main when unset), ctest label "widgets". The latency figure is printed by
# widgets_latency (label "widgets", not asserted).
find_package(Qt6 REQUIRED COMPONENTS Test Widgets Svg)

add_executable(test_widgets
  widget_test_main.cpp widget_test_util.h widget_test_util.cpp
  test_thinning.cpp test_ballbar.cpp test_slider_scale.cpp test_document.cpp
  test_runner.cpp test_panels.cpp test_draw.cpp test_export.cpp test_window.cpp
  test_cutting_panel.cpp test_report.cpp test_compare.cpp test_fields.cpp test_window_files.cpp
  test_stress.cpp test_capture_gui.cpp test_tuning_dock.cpp)
target_link_libraries(test_widgets PRIVATE contourlab_widgets Qt6::Test Qt6::Svg GTest::gtest)
target_compile_definitions(test_widgets PRIVATE CONTOURLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(test_widgets PROPERTIES AUTOMOC ON)
contourlab_warnings(test_widgets)
gtest_discover_tests(test_widgets DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

add_executable(widgets_latency widget_test_main.cpp widget_test_util.h widget_test_util.cpp test_latency.cpp)
target_link_libraries(widgets_latency PRIVATE contourlab_widgets Qt6::Test GTest::gtest)
target_compile_definitions(widgets_latency PRIVATE CONTOURLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
contourlab_warnings(widgets_latency)
add_test(NAME widgets_latency COMMAND widgets_latency)
set_tests_properties(widgets_latency PROPERTIES LABELS widgets ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
