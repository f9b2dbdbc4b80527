# The engine: C++20 + Eigen, no Qt. One static library per area (cl_<area>), so
# each area builds and tests on its own; contourlab_core links them all.
#
# Area dependencies (no cycles; docs/architecture.md has the table):
#   util <- geometry <- gcode
#   util <- plant, cutting
#   geometry <- motion, estimate <- control
#   geometry <- analysis (circle fit, ballbar figures)
#   everything above <- sim <- io <- study
#   io, sim <- capture (recorded runs: reader, analyse, identify)
#   analysis, io, sim <- ballbar (circular-test runs)
#   io, sim <- frequency (exact loop analysis, measured response, relay autotune)
#   frequency, study <- tune (the optimiser on the contour error)
function(contourlab_area target)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${target} STATIC ${A_SOURCES})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(${target} PUBLIC ${A_DEPS} PRIVATE ${A_PRIVATE_DEPS})
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  contourlab_warnings(${target})
endfunction()

set(CONTOURLAB_AREAS util geometry gcode plant cutting motion estimate control analysis sim io study capture ballbar frequency tune)
foreach(area ${CONTOURLAB_AREAS})
  add_subdirectory(${area})
endforeach()

add_library(contourlab_core INTERFACE)
add_library(ContourLab::core ALIAS contourlab_core)
foreach(area ${CONTOURLAB_AREAS})
  if(TARGET cl_${area})
    target_link_libraries(contourlab_core INTERFACE cl_${area})
  endif()
endforeach()
