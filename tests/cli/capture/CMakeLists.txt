# Golden tests of analyse / identify / export (docs/captures.md). Values derived by
# hand are noted beside their cases.
set(C @SRC@/tests/cli/capture/cases)
set(R @SRC@/resources/captures)

# Five samples along x, path the x axis: eps_real = |y| = 0, 1, 2, 2, 1 um, so peak
# 0.002 mm, mean 0.0012 mm, ISE 1e-5 mm^2, RMS sqrt(1e-5 / 5) = 0.001414 mm;
# ex = 0, 0.01, 0.01, 0.01, 0.01 mm.
contourlab_cli_golden(NAME capture.analyse_small
  ARGS analyse ${C}/small_line.json --out @OUT@/a --quiet
  FILES a/metrics.json golden/small_metrics.json a/trace.csv golden/small_trace.csv)
contourlab_cli_golden(NAME capture.analyse_example
  ARGS analyse ${R}/circle_capture.json --out @OUT@/a
  STDOUT golden/example_analyse.txt)
contourlab_cli_golden(NAME capture.analyse_trace_format
  ARGS analyse ${R}/circle_trace.json --out @OUT@/a --quiet
  FILES a/metrics.json golden/example_trace_metrics.json)
contourlab_cli_golden(NAME capture.identify_example
  ARGS identify ${R}/circle_capture.json --plant type1 --out @OUT@/f
  STDOUT golden/example_identify.txt)
contourlab_cli_golden(NAME capture.identify_not_converged
  ARGS identify ${R}/circle_capture.json --plant type1 --max-evaluations 2 --out @OUT@/f
  EXIT 3 ABSENT f/fit.json f/identified.json)

# Seed 001 Table 2 axis X: K = 10, kp = 5, kd = 0.1 -> P = 50, D = 1 (velocity output).
contourlab_cli_golden(NAME capture.export_seed001
  ARGS export linuxcnc @SRC@/resources/scenarios/seed001_table2_pid.json --axis x
  STDOUT golden/export_seed001_x.txt)
# kp 5, ki 3, kd 0.1, full feed-forward, |u| <= 10, K = 10, tau = 45 ms:
# P 50, I 30, D 1, FF1 1, FF2 0.045, MAX_OUTPUT 100 mm/s; in inch the same gains and
# MAX_OUTPUT 100 / 25.4 = 3.937007874015748 in/s.
contourlab_cli_golden(NAME capture.export_ff_inch
  ARGS export linuxcnc ${C}/ff_saturation.json --axis x --units inch
  STDOUT golden/export_ff_inch.txt)
# Mass-friction axis: drive units (N): P 5, I 20, D 0.01, FF1 = B = 0.01.
contourlab_cli_golden(NAME capture.export_mass_friction
  ARGS export linuxcnc ${C}/ff_saturation.json --axis y
  STDOUT golden/export_mass_friction_y.txt)
contourlab_cli_golden(NAME capture.export_json
  ARGS export json ${C}/ff_saturation.json
  STDOUT golden/export_json.txt)

# Bad input: one located line, exit 2, no files.
foreach(bad no_commanded mismatched far_path backwards)
  contourlab_cli_golden(NAME capture.bad_${bad}
    ARGS analyse ${C}/${bad}.json --out @OUT@/a
    EXIT 2 STDERR golden/bad_${bad}.txt ABSENT a)
endforeach()
