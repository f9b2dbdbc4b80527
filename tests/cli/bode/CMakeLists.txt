# Golden-file tests of `contourlab-cli bode` (issue 13). Regenerate with
#   CONTOURLAB_UPDATE_GOLDEN=1 ctest -R cli.bode
# and review the diff. Cases run in this folder with relative names.
set(c cases)

# Type-1 + P: the margins of K kp / (s (tau s + 1)) under the ZOH, derived by hand from
# G(z) = K [(T - tau(1-a)) z + tau(1-a) - a T] / ((z-1)(z-a)), a = e^{-T/tau}, by
# bisection (not by our code): PM / GM / crossover / phase crossover, K_v = kp K
# (seed 001 eq 2), the following error f / K_v and seed 001 eq 1 on a 45-degree line,
# all to a relative 1e-6 (the brief asks for 0.1 degree / 0.01 dB).
contourlab_cli_golden(NAME bode.type1_p ARGS bode ${c}/type1_p.json --out @OUT@ --points 40
  STDOUT golden/type1_p.txt
  FILES frequency.json golden/type1_p.frequency.json bode.csv golden/type1_p.bode.csv
  VALUES "frequency.json|/axes/x/phase_margin_deg|35.807387|1e-6"
         "frequency.json|/axes/x/gain_margin_db|32.073429|1e-6"
         "frequency.json|/axes/x/crossover_hz|4.751412|1e-6"
         "frequency.json|/axes/x/phase_crossover_hz|33.490984|1e-6"
         "frequency.json|/axes/x/kv_per_s|50|1e-6"
         "frequency.json|/axes/x/following_error_mm|1.24|1e-6"
         "frequency.json|/axes/y/phase_margin_deg|28.143065|1e-6"
         "frequency.json|/axes/y/gain_margin_db|30.849543|1e-6"
         "frequency.json|/axes/y/crossover_hz|4.428183|1e-6"
         "frequency.json|/axes/y/kv_per_s|57.5|1e-6"
         "frequency.json|/mismatch/line45_contour_error_mm|0.0808695652|1e-6")

# The default machine of resources/scenarios (the worked example of docs/tuning.md).
contourlab_cli_golden(NAME bode.default ARGS bode @SRC@/resources/scenarios/default.json --out @OUT@
  STDOUT golden/default.txt)

# Bad input: one located line, exit 2, nothing written.
contourlab_cli_golden(NAME bode.no_viscous ARGS bode ${c}/no_viscous.json --out @OUT@/res EXIT 2
  STDOUT golden/empty.txt STDERR golden/no_viscous.err ABSENT res)
contourlab_cli_golden(NAME bode.no_out ARGS bode ${c}/type1_p.json EXIT 2 STDERR golden/no_out.err)
contourlab_cli_golden(NAME bode.bad_points ARGS bode ${c}/type1_p.json --out @OUT@/res --points 1 EXIT 2
  STDERR golden/bad_points.err ABSENT res)

# --measured: every axis excited by a periodic PRBS on the nonlinear simulator; on this
# linear plant the measured L is the exact one (bound 1 % / 1 degree), coherence 1.
contourlab_cli_golden(NAME bode.measured_prbs ARGS bode ${c}/type1_p.json --out @OUT@ --measured prbs --quiet
  STDOUT golden/empty.txt
  VALUES "frequency.json|/axes/x/measured_max_L_error|0|0.01"
         "frequency.json|/axes/x/measured_max_L_error_deg|0|1"
         "frequency.json|/axes/y/measured_max_L_error|0|0.01"
         "frequency.json|/axes/y/measured_mean_coherence|1|0.001")
contourlab_cli_golden(NAME bode.measured_chirp ARGS bode ${c}/type1_p.json --out @OUT@ --measured chirp --quiet
  STDOUT golden/empty.txt
  VALUES "frequency.json|/axes/x/measured_max_L_error|0|0.01"
         "frequency.json|/axes/y/measured_max_L_error_deg|0|1")
contourlab_cli_golden(NAME bode.measured_bad ARGS bode ${c}/type1_p.json --out @OUT@/res --measured sine EXIT 2
  STDERR golden/measured_bad.err ABSENT res)

# bode CAPTURE.json: a recording whose setpoint carries a periodic PRBS (order 8, four
# periods in steady state, written by a script from y_k = a y_{k-1} + (1 - a) r_{k-1},
# a = 0.9 / 0.8, with the drive input of the integrating plant b = 0.05). The -3 dB bins
# of T = (1 - a) z^-1 / (1 - a z^-1), found by hand on the 255-sample grid: bin 5
# (19.6078 Hz) and bin 10 (39.2157 Hz); coherence 1 (noise-free, periodic).
contourlab_cli_golden(NAME bode.capture_excited ARGS bode ${c}/excited.json --out @OUT@ --periodic --segment 255
  STDOUT golden/capture_excited.txt
  VALUES "frequency.json|/axes/x/bandwidth_hz|19.6078431|1e-6"
         "frequency.json|/axes/y/bandwidth_hz|39.2156863|1e-6"
         "frequency.json|/axes/x/mean_coherence|1|1e-9"
         "frequency.json|/axes/y/excited_bins|127|0")
contourlab_cli_golden(NAME bode.capture_scenario_option ARGS bode ${c}/excited.json --out @OUT@/res --points 10 EXIT 2
  STDERR golden/capture_scenario_option.err ABSENT res)
contourlab_cli_golden(NAME bode.capture_option_on_scenario ARGS bode ${c}/type1_p.json --out @OUT@/res --segment 64 EXIT 2
  STDERR golden/capture_option_on_scenario.err ABSENT res)
