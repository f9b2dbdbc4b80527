# contourlab-cli run --save-weights: the net trained in 10 passes of the seed 000
# circle (Table 3) is written as a weights file (docs/neuro.md); without a neuro
# controller the flag is an error and nothing is written.
contourlab_cli_golden(NAME neuro_weights.save
  ARGS run @SRC@/resources/scenarios/papers/seed000_table3_circle_nn10.json --out @OUT@/res --no-trace --quiet
       --save-weights @OUT@/net.json
  STDOUT golden/empty.txt FILES net.json golden/circle_nn10.net.json
  # Derived from the preset and seed 000: 5 hidden neurons, 8 inputs (eq 20, 2 axes),
  # one output per axis, 10 passes.
  VALUES "net.json|#/hidden_weights|5|0" "net.json|#/hidden_weights/0|8|0" "net.json|#/output_weights|2|0"
         "net.json|#/output_weights/0|5|0" "net.json|/passes|10|0" "net.json|/input_count|8|0")
# A failure while the output is written (the weights file cannot be created) leaves an
# earlier run's folder untouched.
contourlab_cli_golden(NAME neuro_weights.failure_keeps_old_results
  ARGS run @SRC@/resources/scenarios/papers/seed000_table3_circle_nn10.json --out @OUT@/res --no-trace --quiet
       --save-weights @OUT@/no/such/folder/net.json
  BEFORE ../run/before/old_results EXIT 2 STDOUT golden/empty.txt STDERR golden/unwritable.stderr
  FILES res/metrics.json ../run/before/old_results/res/metrics.json res/trace.csv ../run/before/old_results/res/trace.csv)
contourlab_cli_golden(NAME neuro_weights.not_neuro
  ARGS run @SRC@/resources/scenarios/papers/seed000_table3_circle_pid.json --out @OUT@/res --save-weights @OUT@/net.json
  EXIT 2 STDOUT golden/empty.txt STDERR golden/not_neuro.stderr ABSENT res net.json)
