# contourlab_core: the engine. C++20 + Eigen, no Qt.
add_library(contourlab_core STATIC)
add_library(ContourLab::core ALIAS contourlab_core)
target_include_directories(contourlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(contourlab_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE Boost::headers PkgConfig::DXFLIB Threads::Threads)
target_compile_features(contourlab_core PUBLIC cxx_std_20)
contourlab_warnings(contourlab_core)
set_target_properties(contourlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Each area lists its own sources (target_sources) so that areas can be worked on
# independently.
foreach(area util params geometry motion plant estimate control sim io cutting gcode)
  add_subdirectory(${area})
endforeach()
