# contourlab_help: Help > User guide (the Markdown guide in a QTextBrowser), the
# docks' "?" title bars and Help > About. Qt Widgets only; the main window links it.
add_library(contourlab_help STATIC
  help_sections.h help_sections.cpp help_browser.h help_browser.cpp
  dock_help.h dock_help.cpp about.h about.cpp)
set_target_properties(contourlab_help PROPERTIES AUTOMOC ON)
target_include_directories(contourlab_help PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(contourlab_help PUBLIC Qt6::Widgets contourlab_version)
target_compile_definitions(contourlab_help PRIVATE CONTOURLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
contourlab_warnings(contourlab_help)

# The versions About shows: the ones this build found.
set(defs "")
find_path(CL_QCUSTOMPLOT_INCLUDE qcustomplot.h)
if(CL_QCUSTOMPLOT_INCLUDE)
  file(STRINGS "${CL_QCUSTOMPLOT_INCLUDE}/qcustomplot.h" v REGEX "define QCUSTOMPLOT_VERSION_STR")
  string(REGEX MATCH "\"([0-9.]+)\"" v "${v}")
  list(APPEND defs CL_QCUSTOMPLOT_VERSION="${CMAKE_MATCH_1}")
endif()
if(TARGET contourlab_view3d)
  list(APPEND defs CL_HAVE_VTK=1)
  if(VTK_DIR AND EXISTS "${VTK_DIR}/vtk-config-version.cmake")
    include("${VTK_DIR}/vtk-config-version.cmake")
    list(APPEND defs CL_VTK_VERSION="${PACKAGE_VERSION}")
  endif()
endif()
find_package(NLopt QUIET CONFIG)
foreach(pair "EIGEN;Eigen3_VERSION" "JSON;nlohmann_json_VERSION" "DXFLIB;DXFLIB_VERSION" "NLOPT;NLopt_VERSION"
        "BOOST;Boost_VERSION")
  list(GET pair 0 key)
  list(GET pair 1 var)
  if(DEFINED ${var} AND NOT "${${var}}" STREQUAL "")
    list(APPEND defs CL_${key}_VERSION="${${var}}")
  endif()
endforeach()
target_compile_definitions(contourlab_help PRIVATE ${defs})
