# Tests of the VTK 3-D view (issue 8). test_view3d_geometry needs no display (the
# decimation, camera and colour maths); test_view3d_display renders with OpenGL and has
# the ctest label "display" (packaging/test.sh runs those under xvfb-run).
if(NOT TARGET contourlab_view3d)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test Widgets OpenGLWidgets)

add_executable(test_view3d_geometry
  test_decimate.cpp test_path_geometry.cpp test_camera_math.cpp)
target_link_libraries(test_view3d_geometry PRIVATE contourlab_view3d GTest::gtest GTest::gtest_main)
contourlab_warnings(test_view3d_geometry)
gtest_discover_tests(test_view3d_geometry DISCOVERY_TIMEOUT 60 PROPERTIES LABELS widgets)

add_executable(test_view3d_display test_display.cpp view3d_test_data.h view3d_test_data.cpp)
set_target_properties(test_view3d_display PROPERTIES AUTOMOC ON)
target_link_libraries(test_view3d_display PRIVATE contourlab_view3d Qt6::Test Qt6::Widgets Qt6::OpenGLWidgets)
contourlab_warnings(test_view3d_display)
add_test(NAME view3d_display COMMAND test_view3d_display)
set_tests_properties(view3d_display PROPERTIES LABELS display TIMEOUT 300)

# Figures for the report: setData of 1,000,000 samples, frame time while orbiting
# (run it under xvfb-run; not a test).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(view3d_bench bench_view3d.cpp view3d_test_data.h view3d_test_data.cpp)
  target_link_libraries(view3d_bench PRIVATE contourlab_view3d Qt6::Test Qt6::Widgets Qt6::OpenGLWidgets
                        benchmark::benchmark)
  contourlab_warnings(view3d_bench)
endif()
