# contourlab-cli run --save-weights: the net trained in 10 passes of the seed 000
# circle (Table 3) is written as a weights file (docs/neuro.md); without a neuro
# controller the flag is an error and nothing is written.
contourlab_cli_golden(NAME neuro_weights.save
  ARGS run @SRC@/resources/scenarios/papers/seed000_table3_circle_nn10.json --out @OUT@/res --no-trace --quiet
       --save-weights @OUT@/net.json
  STDOUT golden/empty.txt FILES net.json golden/circle_nn10.net.json)
contourlab_cli_golden(NAME neuro_weights.not_neuro
  ARGS run @SRC@/resources/scenarios/papers/seed000_table3_circle_pid.json --out @OUT@/res --save-weights @OUT@/net.json
  EXIT 2 STDOUT golden/empty.txt STDERR golden/not_neuro.stderr ABSENT res net.json)
