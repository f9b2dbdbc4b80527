# Installs BUILD into PREFIX and checks the installed tree works on its own.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
set(expect bin/contourlab-cli share/contourlab/scenarios/default.json
    share/contourlab/scenarios/examples/pocket.ngc share/contourlab/data/cutting_tests_lee1998.csv)
if(GUI)
  list(APPEND expect bin/contourlab share/applications/contourlab.desktop)
endif()
foreach(f ${expect})
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
execute_process(COMMAND "${PREFIX}/bin/contourlab-cli" run
                        "${PREFIX}/share/contourlab/scenarios/examples/gcode_pocket.json" --out "${PREFIX}/run" --quiet
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${PREFIX}/run/metrics.json")
  message(FATAL_ERROR "installed contourlab-cli run failed (${rc}): ${err}")
endif()
file(REMOVE_RECURSE "${PREFIX}")
