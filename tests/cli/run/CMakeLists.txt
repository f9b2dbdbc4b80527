# contourlab-cli run: outputs and every kind of bad scenario.
contourlab_cli_golden(NAME run.line45 ARGS run cases/line45.json --out @OUT@/res
  STDOUT golden/line45.stdout FILES res/metrics.json golden/line45.metrics.json res/trace.csv golden/line45.trace.csv)
foreach(bad malformed unknown_key negative_tau zero_line zero_T wrong_type)
  contourlab_cli_golden(NAME run.${bad} ARGS run cases/${bad}.json --out @OUT@/res EXIT 2
    STDOUT golden/empty.txt STDERR golden/${bad}.stderr ABSENT res)
endforeach()
contourlab_cli_golden(NAME run.unstable ARGS run cases/unstable.json --out @OUT@/res EXIT 3
  STDOUT golden/empty.txt STDERR golden/unstable.stderr ABSENT res)
contourlab_cli_golden(NAME run.missing_file ARGS run cases/nope.json --out @OUT@/res EXIT 2
  STDOUT golden/empty.txt STDERR golden/missing_file.stderr ABSENT res)
contourlab_cli_golden(NAME run.no_out ARGS run cases/line45.json EXIT 2 STDERR golden/no_out.stderr)
# Issue 15 item 4: absurd runs are refused before anything is allocated (they ran
# for about a minute into std::bad_alloc), with the key and the estimate; the
# timeout keeps them fast. --max-samples raises the limit, and a bad value of it is
# an error of the option.
foreach(bad budget_feed budget_radius budget_T budget_passes)
  contourlab_cli_golden(NAME run.${bad} ARGS run cases/${bad}.json --out @OUT@/res EXIT 2
    STDOUT golden/empty.txt STDERR golden/${bad}.stderr ABSENT res)
  set_tests_properties(cli.run.${bad} PROPERTIES TIMEOUT 10)
endforeach()
contourlab_cli_golden(NAME run.budget_option ARGS run cases/budget_memory.json --out @OUT@/res --max-samples 1e20
  EXIT 2 STDOUT golden/empty.txt STDERR golden/budget_option.stderr ABSENT res)
set_tests_properties(cli.run.budget_option PROPERTIES TIMEOUT 10)
contourlab_cli_golden(NAME run.max_samples_bad ARGS run cases/line45.json --out @OUT@/res --max-samples 0.5
  EXIT 2 STDOUT golden/empty.txt STDERR golden/max_samples_bad.stderr ABSENT res)
contourlab_cli_golden(NAME run.line45_no_trace ARGS run cases/line45.json --out @OUT@/res --no-trace --max-samples 1000
  STDOUT golden/line45.stdout FILES res/metrics.json golden/line45.metrics.json ABSENT res/trace.csv)
