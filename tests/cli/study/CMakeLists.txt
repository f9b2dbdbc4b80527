# Golden-file tests of `contourlab-cli study` (issue 3). Regenerate with
#   CONTOURLAB_UPDATE_GOLDEN=1 ctest -R cli.study
# and review the diff. The cases run in this folder with relative names, so the
# outputs hold no machine-specific path.
set(c cases)

# A matrix with a sweep, a pinned estimator, metric templates and paper numbers;
# the table is the same with one thread or all of them.
contourlab_cli_golden(NAME study.matrix ARGS study ${c}/matrix.study.json --out @OUT@
  STDOUT golden/matrix.md FILES study.csv golden/matrix.csv study.md golden/matrix.md)
contourlab_cli_golden(NAME study.matrix_one_thread ARGS study ${c}/matrix.study.json --out @OUT@ --threads 1 --quiet
  STDOUT golden/empty.txt FILES study.csv golden/matrix.csv study.md golden/matrix.md)

# Bad input: one located line, exit 2, nothing written.
foreach(bad bad_key bad_sweep bad_3d bad_estimator bad_base bad_param)
  contourlab_cli_golden(NAME study.${bad} ARGS study ${c}/${bad}.study.json --out @OUT@/tables EXIT 2
    STDOUT golden/empty.txt STDERR golden/${bad}.err)
endforeach()
contourlab_cli_golden(NAME study.no_out ARGS study ${c}/matrix.study.json EXIT 2
  STDERR golden/no_out.err)
contourlab_cli_golden(NAME study.bad_threads ARGS study ${c}/matrix.study.json --out @OUT@ --threads 0 EXIT 2
  STDERR golden/bad_threads.err)

# A run that diverges is a row marked unstable (with the reason under the table and a
# warning on stderr); the other rows and the exit code are unaffected.
contourlab_cli_golden(NAME study.unstable ARGS study ${c}/unstable.study.json --out @OUT@
  STDOUT golden/unstable.md STDERR golden/unstable.err FILES study.csv golden/unstable.csv)
