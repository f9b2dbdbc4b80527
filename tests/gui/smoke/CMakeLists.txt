# Smoke test of the desktop application under a real X server (label "display";
# packaging/test.sh runs these under xvfb-run): starts `contourlab SCENARIO
# --screenshot FILE --view V` for several views and checks each PNG is a real
# window picture (size, many colours, no large blank area).
if(NOT TARGET contourlab)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Gui Core)
add_executable(gui_smoke smoke_main.cpp)
target_link_libraries(gui_smoke PRIVATE Qt6::Gui Qt6::Core)
contourlab_warnings(gui_smoke)
foreach(view xy polar time 3d)
  add_test(NAME gui_smoke_${view}
           COMMAND gui_smoke $<TARGET_FILE:contourlab>
                   ${PROJECT_SOURCE_DIR}/resources/scenarios/default.json ${view}
                   ${CMAKE_CURRENT_BINARY_DIR}/smoke_${view}.png)
  set_tests_properties(gui_smoke_${view} PROPERTIES LABELS display TIMEOUT 180)
endforeach()
add_test(NAME gui_smoke_bad_file
         COMMAND gui_smoke $<TARGET_FILE:contourlab> ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenario.json xy
                 ${CMAKE_CURRENT_BINARY_DIR}/smoke_bad.png --expect-error)
set_tests_properties(gui_smoke_bad_file PROPERTIES LABELS display TIMEOUT 60)
# Bad command-line values: exit code 2 and the one-line error (both checked; ctest's
# PASS_REGULAR_EXPRESSION alone would ignore the exit code).
add_test(NAME gui_cli_bad_magnify
         COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:contourlab>
                 "-DARGS=${PROJECT_SOURCE_DIR}/resources/scenarios/default.json|--magnify|0|--screenshot|${CMAKE_CURRENT_BINARY_DIR}/never.png"
                 -DEXIT=2 "-DMESSAGE=error: --magnify needs a number from 1 to 10000"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.cmake)
set_tests_properties(gui_cli_bad_magnify PROPERTIES LABELS widgets TIMEOUT 60
                     ENVIRONMENT QT_QPA_PLATFORM=offscreen)
