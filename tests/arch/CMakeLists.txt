# Architecture checks that need no build: the include order of core/ areas.
add_test(NAME arch.include_order
         COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
set_tests_properties(arch.include_order PROPERTIES LABELS arch)
