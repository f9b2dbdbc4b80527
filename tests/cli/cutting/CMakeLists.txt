# Golden-file tests of `contourlab-cli cutting` (seed 003). Regenerate with
#   CONTOURLAB_UPDATE_GOLDEN=1 ctest -R cli.cutting
# and review the diff. The cases run in this folder with relative paths, so the
# outputs hold no machine-specific path.
set(data ../../../resources/data/cutting_tests_lee1998.csv)
set(here data)
set(tool --diameter 16 --flutes 2 --helix-deg 30 --radial 2 --rpm 600 --feed 85)
# Values derived by hand (beside the snapshots): test 1 of seed 003 Table 5 has the
# experimental K_T = 0.4047e4 N/mm^2 and K_R = 0.5076, identified from its measured
# average forces (Table 2: Fx 294.2 N, Fy 409.4 N); every fit reports them per test.
set(paper_test1 "stdout|/per_test/0/kt_n_per_mm2|4047|2e-4" "stdout|/per_test/0/kr|0.5076|2e-4")

# identify: Table 5's experiment columns for the 18 published tests.
contourlab_cli_golden(NAME cutting.identify_lee1998 ARGS cutting identify ${data}
  STDOUT golden/identify_lee1998.csv STDERR golden/empty.txt)
# Tests without a physical solution: a status column and a warning each.
contourlab_cli_golden(NAME cutting.identify_no_solution ARGS cutting identify ${here}/mixed.csv
  STDOUT golden/identify_mixed.csv STDERR golden/identify_mixed.err)

# fit: the model and per-test errors as JSON; --out saves the model.
contourlab_cli_golden(NAME cutting.fit_lms_a ARGS cutting fit ${data} --method lms-a
  STDOUT golden/fit_lms_a.json VALUES ${paper_test1} "stdout|/used|18|0")
contourlab_cli_golden(NAME cutting.fit_lms_b ARGS cutting fit ${data} --method lms-b
  STDOUT golden/fit_lms_b.json VALUES ${paper_test1})
# --out: run in the case's output folder so the model lands there.
contourlab_cli_golden(NAME cutting.fit_lms_b_out
  ARGS cutting fit ${CMAKE_CURRENT_SOURCE_DIR}/${data} --method lms-b --out lms_b.json
  WORKDIR ${CMAKE_CURRENT_BINARY_DIR}/out/cutting.fit_lms_b_out
  FILES lms_b.json golden/lms_b_model.json)
contourlab_cli_golden(NAME cutting.fit_nn ARGS cutting fit ${data} --method nn --hidden 5 --epochs 400 --seed 3
  STDOUT golden/fit_nn.json VALUES ${paper_test1} "stdout|/training/hidden|5|0")
contourlab_cli_golden(NAME cutting.fit_nn_holdout
  ARGS cutting fit ${data} --method nn --hidden 8 --omit 6 --repeats 3 --seed 1 --epochs 3000
  STDOUT golden/fit_nn_holdout.json
  VALUES "stdout|#/study/omitted|6|0" "stdout|/study/trained_on|12|0" "stdout|#/study/nets|3|0")
contourlab_cli_golden(NAME cutting.fit_lms_holdout ARGS cutting fit ${data} --method lms-b --omit 4 --seed 2
  STDOUT golden/fit_lms_holdout.json VALUES "stdout|#/study/omitted|4|0" "stdout|/study/trained_on|14|0")
contourlab_cli_golden(NAME cutting.fit_excludes_no_solution ARGS cutting fit ${here}/mixed.csv --method lms-a
  STDOUT golden/fit_mixed.json)

# forces: time series from fixed coefficients and from a model file.
# Test 1's coefficients give back test 1's measured average forces (Table 2, 294.2 N and
# 409.4 N; the closed-form average of eq 7 is 294.23 / 409.46 N): the mean of one
# revolution in 36 steps of 50 discs is within 0.5 % of them. One revolution at 600 rpm
# is 0.1 s: row 2 is at 0.1 / 36 s and 10 degrees.
contourlab_cli_golden(NAME cutting.forces_fixed ARGS cutting forces ${tool} --axial 20 --kt 4047 --kr 0.5076 --steps 36
  STDOUT golden/forces_fixed.csv
  VALUES "stdout|fx_n@mean|294.2|5e-3" "stdout|fy_n@mean|409.4|5e-3" "stdout|t_s@2|0.002777777778|1e-8"
         "stdout|angle_deg@2|10|1e-12")
contourlab_cli_golden(NAME cutting.forces_model_up
  ARGS cutting forces ${tool} --axial 12 --model ../../../resources/data/lee1998_table4_lms_a.json --up --revs 2 --steps 12 --discs 10
  STDOUT golden/forces_model_up.csv
  # 2 revolutions of 12 steps at 600 rpm: rows every 0.1/12 s and 30 degrees, the last at
  # 23 steps. (The mean of so coarse a series is not the closed-form average: not checked.)
  VALUES "stdout|t_s@2|0.008333333333|1e-8" "stdout|angle_deg@24|690|1e-12")

# Bad input: exit 2, one error line, nothing on stdout.
function(cutting_error name)
  contourlab_cli_golden(NAME cutting.error_${name} ARGS ${ARGN} EXIT 2
    STDOUT golden/empty.txt STDERR golden/error_${name}.err)
endfunction()
cutting_error(bad_cell cutting identify ${here}/bad_cell.csv)
cutting_error(missing_column cutting identify ${here}/missing_column.csv)
cutting_error(unknown_column cutting fit ${here}/unknown_column.csv --method lms-a)
cutting_error(missing_file cutting identify ${here}/no_such_file.csv)
cutting_error(no_subcommand cutting)
cutting_error(unknown_subcommand cutting trace ${data})
cutting_error(unknown_method cutting fit ${data} --method poly)
cutting_error(hidden_without_nn cutting fit ${data} --method lms-a --hidden 30)
cutting_error(repeats_without_nn cutting fit ${data} --method lms-b --repeats 5)
cutting_error(omit_too_many cutting fit ${data} --method nn --omit 17)
cutting_error(out_unwritable cutting fit ${data} --method lms-a --out no/such/dir/m.json)
cutting_error(negative_depth cutting forces ${tool} --axial -3 --kt 4047 --kr 0.5)
cutting_error(radial_over_diameter cutting forces --diameter 16 --flutes 2 --helix-deg 30 --radial 20 --axial 20
  --rpm 600 --feed 85 --kt 4047 --kr 0.5)
cutting_error(zero_flutes cutting forces --diameter 16 --flutes 0 --helix-deg 30 --radial 2 --axial 20 --rpm 600
  --feed 85 --kt 4047 --kr 0.5)
cutting_error(unknown_option cutting forces ${tool} --axial 20 --kt 4047 --kr 0.5 --feed2 1)
cutting_error(not_a_number cutting forces --diameter 16 --flutes 2 --helix-deg 30 --radial 2 --axial 20 --rpm fast
  --feed 85 --kt 4047 --kr 0.5)
cutting_error(repeated_option cutting forces ${tool} --axial 20 --axial 12 --kt 4047 --kr 0.5)
cutting_error(no_coefficients cutting forces ${tool} --axial 20 --kr 0.5)
cutting_error(kt_and_model cutting forces ${tool} --axial 20 --kt 4047 --kr 0.5 --model m.json)
cutting_error(bad_model_file cutting forces ${tool} --axial 20 --model ${here}/bad_model.json)
