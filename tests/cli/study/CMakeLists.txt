# Golden-file tests of `contourlab-cli study` (issue 3). Regenerate with
#   CONTOURLAB_UPDATE_GOLDEN=1 ctest -R cli.study
# and review the diff. The cases run in this folder with relative names, so the
# outputs hold no machine-specific path.
set(c cases)

# A matrix with a sweep, a pinned estimator, metric templates and paper numbers;
# the table is the same with one thread or all of them.
# Derived by hand: the knot-point model's error is the chord sagitta (f T)^2 kappa / 8
# (seed 001 section III): on the arc (R 5 mm, 30 mm/s, T 1 ms) 0.03^2 / 40 = 2.25e-5 mm
# (row 9); on the parabola y = 0.1 x^2 at 40 mm/s, kappa = 2a = 0.2 at the vertex:
# 0.04^2 * 0.2 / 8 = 4e-5 mm (row 2; the knots do not fall on the vertex exactly, 1 %).
contourlab_cli_golden(NAME study.matrix ARGS study ${c}/matrix.study.json --out @OUT@
  STDOUT golden/matrix.md FILES study.csv golden/matrix.csv study.md golden/matrix.md
  VALUES "study.csv|estimators.{estimator}.peak_diff_mm@9|2.25e-5|1e-3"
         "study.csv|estimators.{estimator}.peak_diff_mm@2|4e-5|0.01")
# A study writes its folder as one unit too: an earlier run's files do not survive.
contourlab_cli_golden(NAME study.replaces_stale_results ARGS study ${c}/matrix.study.json --out @OUT@/tables --quiet
  BEFORE before STDOUT golden/empty.txt FILES tables/study.csv golden/matrix.csv ABSENT tables/trace.csv tables/metrics.json)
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
