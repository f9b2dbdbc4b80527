# Golden-file tests of `contourlab-cli autotune` (issue 13). Regenerate with
#   CONTOURLAB_UPDATE_GOLDEN=1 ctest -R cli.autotune
# and review the diff. Cases run in this folder with relative names.
set(c cases)

# Type-1 + P with a current lag: the relay's K_u and T_u against the -180 degree point
# of K / (s (tau s + 1)(tau_c s + 1)) under the ZOH, derived by hand (partial fractions,
# Z-transform, bisection; not our code): K_u = 41.464137, T_u = 0.06694396 s, within the
# brief's 2 %; the Ziegler-Nichols kp = 0.6 K_u.
contourlab_cli_golden(NAME autotune.type1_p ARGS autotune ${c}/type1_p.json --axis x --out @OUT@
  STDOUT golden/type1_p.txt
  FILES autotune.json golden/type1_p.autotune.json
  VALUES "autotune.json|/ku|41.464137|0.02"
         "autotune.json|/tu_s|0.06694396|0.02"
         "autotune.json|/kp|24.878482|0.02")
contourlab_cli_golden(NAME autotune.type1_p_tl ARGS autotune ${c}/type1_p.json --axis x --rule tl --quiet --out @OUT@
  STDOUT golden/empty.txt
  VALUES "autotune.json|/kp|18.847335|0.02"
         "autotune.json|/ki|127.97227|0.04")

# Bad input: one located line, exit 2, nothing written.
contourlab_cli_golden(NAME autotune.unknown_axis ARGS autotune ${c}/type1_p.json --axis q --out @OUT@/res EXIT 2
  STDOUT golden/empty.txt STDERR golden/unknown_axis.err ABSENT res)
contourlab_cli_golden(NAME autotune.relay_zero ARGS autotune ${c}/type1_p.json --axis x --relay 0 --out @OUT@/res
  EXIT 2 STDOUT golden/empty.txt STDERR golden/relay_zero.err ABSENT res)
contourlab_cli_golden(NAME autotune.relay_negative ARGS autotune ${c}/type1_p.json --axis x --relay -2 --out @OUT@/res
  EXIT 2 STDOUT golden/empty.txt STDERR golden/relay_negative.err ABSENT res)
contourlab_cli_golden(NAME autotune.bad_rule ARGS autotune ${c}/type1_p.json --axis x --rule pessen --out @OUT@/res
  EXIT 2 STDOUT golden/empty.txt STDERR golden/bad_rule.err ABSENT res)
# The relay (2 N) is below the axis's breakaway friction (5.5 N): it never moves, and the
# work budget ends the run with an error at the axis block.
contourlab_cli_golden(NAME autotune.stuck ARGS autotune ${c}/stuck.json --axis y --relay 2 --out @OUT@/res
  EXIT 2 STDOUT golden/empty.txt STDERR golden/stuck.err ABSENT res)
contourlab_cli_golden(NAME autotune.no_axis ARGS autotune ${c}/type1_p.json --out @OUT@/res EXIT 2
  STDERR golden/no_axis.err ABSENT res)
