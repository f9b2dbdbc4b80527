# Runs one contourlab-cli command in one process and under mpirun with 2 ranks and
# requires the output files to be byte for byte the same (issue 13 item 5).
#   -DCLI=... -DMPIEXEC=... -DARGS="study;cases/x.json" -DOUT=dir -DFILES="a;b" -DWORKDIR=dir
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${CLI}" ${ARGS} --out "${OUT}/one" --quiet WORKING_DIRECTORY "${WORKDIR}"
  RESULT_VARIABLE rc1 ERROR_VARIABLE err1)
if(NOT rc1 EQUAL 0)
  message(FATAL_ERROR "one process: exit ${rc1}\n${err1}")
endif()
# Under the asan stage the ranks unwind malloc stacks fully, so that the OpenMPI
# start-up allocations (tests/sanitizers/lsan.supp) are recognised as MPI's even though
# the components that made them are unloaded by then.
if(DEFINED ENV{ASAN_OPTIONS})
  set(ENV{ASAN_OPTIONS} "$ENV{ASAN_OPTIONS}:fast_unwind_on_malloc=0")
endif()
execute_process(COMMAND "${MPIEXEC}" --allow-run-as-root --oversubscribe -np 2 "${CLI}" ${ARGS} --out "${OUT}/two" --quiet
  WORKING_DIRECTORY "${WORKDIR}" RESULT_VARIABLE rc2 OUTPUT_VARIABLE out2 ERROR_VARIABLE err2)
if(NOT rc2 EQUAL 0)
  message(FATAL_ERROR "mpirun -np 2: exit ${rc2}\n${out2}\n${err2}")
endif()
foreach(f ${FILES})
  file(READ "${OUT}/one/${f}" a)
  file(READ "${OUT}/two/${f}" b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${f} differs between one process and 2 MPI ranks (${OUT}/one, ${OUT}/two)")
  endif()
  string(LENGTH "${a}" n)
  message(STATUS "${f}: ${n} bytes, identical")
endforeach()
