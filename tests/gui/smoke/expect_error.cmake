# Runs APP with ARGS and checks that it fails with exit code EXIT and that stderr has
# a line matching MESSAGE (a regular expression; Qt may add its own platform notes).
#   cmake -DAPP=... -DARGS=a|b -DEXIT=2 -DMESSAGE=... -P expect_error.cmake
# (ARGS separated by '|': a ';' escaped in add_test reaches the script as "\;" and
# would make all arguments one file name, so the program opened a window and waited.)
string(REPLACE "|" ";" ARGS "${ARGS}")
execute_process(COMMAND "${APP}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 50)
if(NOT "${rc}" STREQUAL "${EXIT}")
  message(FATAL_ERROR "exit code '${rc}', expected ${EXIT}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT err MATCHES "(^|\n)${MESSAGE}(\n|$)")
  message(FATAL_ERROR "stderr has no line '${MESSAGE}':\n${err}")
endif()
