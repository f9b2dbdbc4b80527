# contourlab-cli run: outputs and every kind of bad scenario.
# Derived by hand: the reference moves f T = 44 mm/s * 1 ms along the 45 deg line, so
# each axis 44/sqrt(2) * 0.001 = 0.03111269837 mm in the first sample; the P law gives
# u = kp e = 5 * that.
contourlab_cli_golden(NAME run.line45 ARGS run cases/line45.json --out @OUT@/res
  STDOUT golden/line45.stdout FILES res/metrics.json golden/line45.metrics.json res/trace.csv golden/line45.trace.csv
  VALUES "res/trace.csv|xr@2|0.03111269837|1e-9" "res/trace.csv|yr@2|0.03111269837|1e-9"
         "res/trace.csv|ux@2|0.1555634919|1e-9" "res/metrics.json|/samples|162|0")
# Seed 001 eq 1: P control of mismatched type-1 axes on a line leaves the steady contour
# error (fx fy / f) (Ky - Kx) / (Kx Ky). Here Kx = kp K = 5 * 10 = 50 /s, Ky = 5 * 11.5 =
# 57.5 /s, fx = fy = 44/sqrt(2) mm/s, f = 44 mm/s: 22 * 7.5 / 2875 = 0.05739130435 mm.
# The line takes 1.93 s, long enough for the lightly damped start-up oscillation (about
# 0.1 mm, decaying as exp(-t / 0.13 s)) to die out: at t = 1.8 s and 1.9 s (rows 1801,
# 1901) what is left is eq 1 to 1e-4. Sign: x lags more (fx / Kx > fy / Ky), so the
# tool is left of the direction of travel and eps_real_signed is negative (SPEC 9).
contourlab_cli_golden(NAME run.line45_eq1 ARGS run cases/line45_long.json --out @OUT@/res --quiet
  STDOUT golden/empty.txt
  VALUES "res/trace.csv|eps_real@1801|0.05739130435|1e-4" "res/trace.csv|eps_real@1901|0.05739130435|1e-4"
         "res/trace.csv|eps_real_signed@1901|-0.05739130435|1e-4")
foreach(bad malformed unknown_key negative_tau zero_line zero_T wrong_type)
  contourlab_cli_golden(NAME run.${bad} ARGS run cases/${bad}.json --out @OUT@/res EXIT 2
    STDOUT golden/empty.txt STDERR golden/${bad}.stderr ABSENT res)
endforeach()
contourlab_cli_golden(NAME run.unstable ARGS run cases/unstable.json --out @OUT@/res EXIT 3
  STDOUT golden/empty.txt STDERR golden/unstable.stderr ABSENT res)
contourlab_cli_golden(NAME run.missing_file ARGS run cases/nope.json --out @OUT@/res EXIT 2
  STDOUT golden/empty.txt STDERR golden/missing_file.stderr ABSENT res)
contourlab_cli_golden(NAME run.no_out ARGS run cases/line45.json EXIT 2 STDERR golden/no_out.stderr)

# The output folder holds exactly one run's files (issue 15 item 7): run B --no-trace
# into the folder of run A replaces it, so A's trace.csv is gone...
contourlab_cli_golden(NAME run.replaces_stale_results ARGS run cases/line45.json --out @OUT@/res --no-trace --quiet
  BEFORE before/old_results STDOUT golden/empty.txt FILES res/metrics.json golden/line45.metrics.json
  ABSENT res/trace.csv)
# ...and a failed run leaves A's results as they were.
contourlab_cli_golden(NAME run.failure_keeps_old_results ARGS run cases/zero_T.json --out @OUT@/res
  BEFORE before/old_results EXIT 2 STDOUT golden/empty.txt STDERR golden/zero_T.stderr
  FILES res/metrics.json before/old_results/res/metrics.json res/trace.csv before/old_results/res/trace.csv)
# A folder with files that are not ContourLab results is never replaced.
contourlab_cli_golden(NAME run.out_holds_other_files ARGS run cases/line45.json --out @OUT@/res
  BEFORE before/user_folder EXIT 2 STDOUT golden/empty.txt STDERR golden/out_holds_other_files.stderr
  FILES res/notes.txt before/user_folder/res/notes.txt res/metrics.json before/user_folder/res/metrics.json)
# --out errors name the argument (item 6): a file, a path through a file, empty.
contourlab_cli_golden(NAME run.out_is_a_file ARGS run cases/line45.json --out @OUT@/res
  BEFORE before/out_is_file EXIT 2 STDOUT golden/empty.txt STDERR golden/out_is_a_file.stderr
  FILES res before/out_is_file/res)
contourlab_cli_golden(NAME run.out_below_a_file ARGS run cases/line45.json --out @OUT@/res/sub
  BEFORE before/out_is_file EXIT 2 STDOUT golden/empty.txt STDERR golden/out_below_a_file.stderr)
contourlab_cli_golden(NAME run.out_empty ARGS run cases/line45.json --out= EXIT 2
  STDOUT golden/empty.txt STDERR golden/out_empty.stderr)
contourlab_cli_golden(NAME run.out_is_the_current_folder ARGS run cases/line45.json --out .
  WORKDIR ${CMAKE_CURRENT_BINARY_DIR} EXIT 2 STDOUT golden/empty.txt STDERR golden/out_is_the_current_folder.stderr)
contourlab_cli_golden(NAME run.flag_with_a_value ARGS run cases/line45.json --out @OUT@/res --quiet=yes EXIT 2
  STDOUT golden/empty.txt STDERR golden/flag_with_a_value.stderr ABSENT res)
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
