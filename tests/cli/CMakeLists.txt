# Golden-file tests of contourlab-cli. Each subfolder adds its cases with
#   contourlab_cli_golden(NAME <name> ARGS <arg>... [EXIT <code>]
#                         [STDOUT <golden file>] [STDERR <golden file>]
#                         [FILES <out file> <golden file> ...] [ABSENT <out path>...]
#                         [WORKDIR <dir>] [BEFORE <dir>] [VALUES "FILE|KEY|EXPECTED|TOL" ...])
# Golden paths are relative to the calling folder. In ARGS, @OUT@ is a fresh
# empty folder for the case and @SRC@ the source tree. Run with
#   CONTOURLAB_UPDATE_GOLDEN=1 ctest -R cli.<name>
# to rewrite the golden files after a deliberate change (review the diff!); the
# rewriting run fails on purpose, and any other value of the variable is an error.
# BEFORE is a folder (relative to the calling folder) copied into @OUT@ before the run.
# VALUES are numbers derived by hand (laws, paper values) checked with a tolerance by
# cli_value_check (value_check.cpp): a golden file alone only repeats our own output.
# ABSENT lists paths under @OUT@ that must not exist afterwards (no partial output).
add_executable(cli_value_check value_check.cpp)
target_link_libraries(cli_value_check PRIVATE nlohmann_json::nlohmann_json)
contourlab_warnings(cli_value_check)

function(contourlab_cli_golden)
  cmake_parse_arguments(G "" "NAME;EXIT;STDOUT;STDERR;WORKDIR;BEFORE" "ARGS;FILES;ABSENT;VALUES" ${ARGN})
  if(NOT DEFINED G_EXIT)
    set(G_EXIT 0)
  endif()
  set(files_abs "")
  set(i 0)
  list(LENGTH G_FILES nf)
  while(i LESS nf)
    list(GET G_FILES ${i} out)
    math(EXPR j "${i} + 1")
    list(GET G_FILES ${j} gold)
    list(APPEND files_abs "${out}=${CMAKE_CURRENT_SOURCE_DIR}/${gold}")
    math(EXPR i "${i} + 2")
  endwhile()
  set(stdout_abs "")
  if(G_STDOUT)
    set(stdout_abs "${CMAKE_CURRENT_SOURCE_DIR}/${G_STDOUT}")
  endif()
  set(stderr_abs "")
  if(G_STDERR)
    set(stderr_abs "${CMAKE_CURRENT_SOURCE_DIR}/${G_STDERR}")
  endif()
  if(NOT G_WORKDIR)
    set(G_WORKDIR ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  string(REPLACE ";" "\\;" args_esc "${G_ARGS}")
  string(REPLACE ";" "\\;" files_esc "${files_abs}")
  string(REPLACE ";" "\\;" absent_esc "${G_ABSENT}")
  string(REPLACE ";" "\\;" values_esc "${G_VALUES}")
  set(before_abs "")
  if(G_BEFORE)
    set(before_abs "${CMAKE_CURRENT_SOURCE_DIR}/${G_BEFORE}")
  endif()
  add_test(NAME cli.${G_NAME}
    COMMAND ${CMAKE_COMMAND}
      -DCLI=$<TARGET_FILE:contourlab-cli>
      -DARGS=${args_esc}
      -DEXPECT_EXIT=${G_EXIT}
      -DSTDOUT_GOLDEN=${stdout_abs}
      -DSTDERR_GOLDEN=${stderr_abs}
      -DFILES=${files_esc}
      -DABSENT=${absent_esc}
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${G_NAME}
      -DSRC=${PROJECT_SOURCE_DIR}
      -DWORKDIR=${G_WORKDIR}
      -DBEFORE=${before_abs}
      -DVALUES=${values_esc}
      -DCHECKER=$<TARGET_FILE:cli_value_check>
      -P ${PROJECT_SOURCE_DIR}/tests/cli/run_golden.cmake)
  set_tests_properties(cli.${G_NAME} PROPERTIES LABELS cli)
endfunction()

file(GLOB cases LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(c ${cases})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${c} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${c}/CMakeLists.txt)
    add_subdirectory(${c})
  endif()
endforeach()
