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
