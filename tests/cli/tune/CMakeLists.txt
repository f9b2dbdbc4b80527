# Golden-file tests of `contourlab-cli tune` (issue 13 item 4). The cases run in
# this folder with relative names, so messages hold no machine-specific path.
# Regenerate the error lines with CONTOURLAB_UPDATE_GOLDEN=1 ctest -R cli.tune.
set(c cases)

# Matched axes: only y's gain moves, x keeps kp 5, so K_v,x = kp K = 50 1/s
# (seed 001 eq 2) and the constraint puts K_v,y within 1 % of it; as written
# K_v,y = 5 * 11.5 = 57.5 1/s.
contourlab_cli_golden(NAME tune.match_axes ARGS tune ${c}/match.tune.json --out @OUT@ --quiet
  STDOUT golden/empty.txt
  VALUES "result.json|/before/scenarios/0/axes/y/kv_per_s|57.5|1e-12"
         "result.json|/after/scenarios/0/axes/x/kv_per_s|50|1e-12"
         "result.json|/after/scenarios/0/axes/y/kv_per_s|50|0.01"
         "result.json|#/values|1|0"
         "history.csv|axes.y.controller.kp@1|5|0")

# Bad input: one located line, exit 2, nothing written.
foreach(bad bad_key bad_min_max bad_log bad_scenario bad_objective bad_type)
  contourlab_cli_golden(NAME tune.${bad} ARGS tune ${c}/${bad}.tune.json --out @OUT@/res EXIT 2
    STDOUT golden/empty.txt STDERR golden/${bad}.err ABSENT res)
endforeach()

# No point meets the constraint: the least-infeasible point is written, the
# constraint is named at its place, exit 2.
contourlab_cli_golden(NAME tune.infeasible ARGS tune ${c}/infeasible.tune.json --out @OUT@ --quiet EXIT 2
  STDOUT golden/empty.txt STDERR golden/infeasible.err
  VALUES "result.json|#/values|1|0" "history.csv|eval@last|10|0")

# MPI (issue 13 item 5): two ranks give the same files as one process -- a set
# whose scenarios are shared out per evaluation, starts shared out among the ranks,
# and a study's cases.
if(CONTOURLAB_CLI_MPI AND CONTOURLAB_MPIEXEC)
  function(contourlab_mpi_compare name workdir files)
    string(REPLACE ";" "\\;" args_esc "${ARGN}")
    string(REPLACE ";" "\\;" files_esc "${files}")
    add_test(NAME cli.${name}
      COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:contourlab-cli> -DMPIEXEC=${CONTOURLAB_MPIEXEC}
        -DARGS=${args_esc} -DFILES=${files_esc} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name} -DWORKDIR=${workdir}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_compare.cmake)
    set_tests_properties(cli.${name} PROPERTIES LABELS "cli;mpi" PROCESSORS 2)
  endfunction()
  set(tuned "result.json;history.csv;tuned.json")
  contourlab_mpi_compare(tune.mpi_set ${CMAKE_CURRENT_SOURCE_DIR} "${tuned}" tune ${c}/set.tune.json)
  contourlab_mpi_compare(tune.mpi_starts ${CMAKE_CURRENT_SOURCE_DIR} "${tuned}" tune ${c}/starts.tune.json)
  contourlab_mpi_compare(study.mpi_matrix ${PROJECT_SOURCE_DIR}/tests/cli/study "study.csv;study.md"
    study cases/matrix.study.json)
endif()
