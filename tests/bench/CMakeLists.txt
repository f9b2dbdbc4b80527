# contourlab-bench: Google Benchmark; one bench_<area>.cpp per area.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(contourlab-bench ${bench_sources})
target_link_libraries(contourlab-bench PRIVATE contourlab_core benchmark::benchmark)
target_compile_definitions(contourlab-bench PRIVATE CONTOURLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
contourlab_warnings(contourlab-bench)
