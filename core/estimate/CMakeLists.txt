# Contour-error models (SPEC section 4): one file per model, one table.
contourlab_area(cl_estimate
  SOURCES
    registry.cpp
    trace_view.cpp
    tangent.cpp
    circle.cpp
    velocity.cpp
    vector_estimate.cpp
    knot_point.cpp
    parametric.cpp
  DEPS cl_geometry cl_util)

# Bridge for core/study (issue 3) until 'study' joins CONTOURLAB_AREAS in
# core/CMakeLists.txt: builds it from here and adds it to contourlab_core at the
# end of core/. Inactive (and removable) once the area is listed.
if(NOT "study" IN_LIST CONTOURLAB_AREAS AND EXISTS ${PROJECT_SOURCE_DIR}/core/study/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/core/study ${CMAKE_BINARY_DIR}/core/study)
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR}/core
                 CALL target_link_libraries contourlab_core INTERFACE cl_study)
endif()
