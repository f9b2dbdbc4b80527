cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK CMake package needs it (see docs/platform.md).
project(ContourLab VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "CNC contouring-control lab")

option(CONTOURLAB_BUILD_GUI "Build the Qt 6 desktop application and widgets" ON)
option(CONTOURLAB_BUILD_VTK "Build the VTK 3-D view (needs CONTOURLAB_BUILD_GUI)" ON)
option(CONTOURLAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CONTOURLAB_BUILD_BENCH "Build contourlab-bench (Google Benchmark)" ON)
option(CONTOURLAB_WERROR "Treat compiler warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ContourLabSettings)
include(ContourLabVersion)
# Installed folders are 0755 whatever the umask of the build (Debian policy, lintian).
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
    WORLD_READ WORLD_EXECUTE)

add_subdirectory(core)
add_subdirectory(app)
if(CONTOURLAB_BUILD_GUI)
  add_subdirectory(widgets)
endif()
if(CONTOURLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(resources)
add_subdirectory(packaging)
