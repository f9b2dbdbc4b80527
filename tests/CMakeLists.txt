find_package(GTest REQUIRED)
include(GoogleTest)

# contourlab_core_test(NAME SOURCES src... [LIBS cl_area...]): one GoogleTest
# executable per area of the core; LIBS defaults to the whole core.
function(contourlab_core_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LIBS)
    set(T_LIBS contourlab_core)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    CONTOURLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CONTOURLAB_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  contourlab_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
endfunction()

add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(arch)
add_subdirectory(fuzz)
if(CONTOURLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CONTOURLAB_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(gui)
endif()
