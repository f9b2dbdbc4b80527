# Golden files of `contourlab-cli gcode` (the G-code, DXF and CSV readers).
# Every expected output was checked by hand against the comments of its
# program; regenerate with CONTOURLAB_UPDATE_GOLDEN=1 ctest -R cli.gcode and
# review the diff.
foreach(p lines_arcs inch incremental_arcs full_circles helices expressions subroutines
          drilling splines offsets polar misc call_file)
  contourlab_cli_golden(NAME gcode.${p}
    ARGS gcode programs/${p}.ngc --segments
    STDOUT expected/${p}.json STDERR expected/empty.txt)
endforeach()

contourlab_cli_golden(NAME gcode.warnings
  ARGS gcode programs/warnings.ngc --segments
  STDOUT expected/warnings.json STDERR expected/warnings.stderr)
contourlab_cli_golden(NAME gcode.summary
  ARGS gcode programs/lines_arcs.ngc --summary --rapid-mm-s 50
  STDOUT expected/lines_arcs.summary.json STDERR expected/empty.txt)
# The trapezoid figure comes from core/motion's profile planner (accelerate
# from rest, stop at corners sharper than 1 degree).
contourlab_cli_golden(NAME gcode.summary_trapezoid
  ARGS gcode programs/lines_arcs.ngc --summary --rapid-mm-s 50 --profile trapezoid --accel-mm-s2 500
  STDOUT expected/lines_arcs.summary_trapezoid.json STDERR expected/empty.txt)
contourlab_cli_golden(NAME gcode.summary_misc
  ARGS gcode programs/misc.ngc --summary
  STDOUT expected/misc.summary.json STDERR expected/empty.txt)
contourlab_cli_golden(NAME gcode.summary_drilling
  ARGS gcode programs/drilling.ngc --summary
  STDOUT expected/drilling.summary.json STDERR expected/empty.txt)
contourlab_cli_golden(NAME gcode.inch_start
  ARGS gcode programs/no_units.ngc --segments --inch
  STDOUT expected/no_units_inch.json STDERR expected/empty.txt)

# LinuxCNC's own sample programs (tests/data/gcode/linuxcnc, GPL-2+): polar
# coordinates in G81 repeats. Every end point of these files equals rs274's
# canonical output in machine coordinates (tests/core/gcode/test_linuxcnc.cpp
# checks that against the .canon files beside the programs).
foreach(p polar hole-circle)
  contourlab_cli_golden(NAME gcode.linuxcnc_${p}
    ARGS gcode ../../data/gcode/linuxcnc/${p}.ngc --segments
    STDOUT expected/linuxcnc_${p}.json STDERR expected/empty.txt)
endforeach()

# DXF and CSV through the same command.
contourlab_cli_golden(NAME gcode.dxf_square
  ARGS gcode ../../data/dxf/square.dxf --segments --layer CUT
  STDOUT expected/square.dxf.json STDERR expected/square.dxf.stderr)
contourlab_cli_golden(NAME gcode.dxf_bulge_summary
  ARGS gcode ../../data/dxf/bulge.dxf --summary --feed-mm-s 10
  STDOUT expected/bulge.dxf.summary.json STDERR expected/empty.txt)
contourlab_cli_golden(NAME gcode.dxf_bulge_summary_no_feed
  ARGS gcode ../../data/dxf/bulge.dxf --summary
  STDOUT expected/bulge.dxf.summary_no_feed.json STDERR expected/empty.txt)
contourlab_cli_golden(NAME gcode.csv_zigzag
  ARGS gcode ../../data/csv/zigzag.csv --segments
  STDOUT expected/zigzag.csv.json STDERR expected/empty.txt)

# Errors: exit code 2, nothing on stdout, one located line on stderr.
foreach(e unterminated_comment unknown_g unknown_m same_group arc_no_centre arc_no_end arc_radius
          bad_expression division_by_zero undefined_parameter unknown_label call_depth structure
          refused_g76)
  contourlab_cli_golden(NAME gcode.error_${e}
    ARGS gcode programs/errors/${e}.ngc --segments EXIT 2
    STDOUT expected/empty.txt STDERR expected/errors/${e}.txt)
endforeach()
contourlab_cli_golden(NAME gcode.error_runaway_loop
  ARGS gcode programs/errors/runaway_loop.ngc --segments --max-loop-iterations 100 EXIT 2
  STDOUT expected/empty.txt STDERR expected/errors/runaway_loop.txt)
contourlab_cli_golden(NAME gcode.error_missing_file
  ARGS gcode programs/none.ngc --summary EXIT 2
  STDOUT expected/empty.txt STDERR expected/errors/missing_file.txt)
contourlab_cli_golden(NAME gcode.error_dxf_truncated
  ARGS gcode ../../data/dxf/truncated.dxf --segments EXIT 2
  STDOUT expected/empty.txt STDERR expected/errors/dxf_truncated.txt)
contourlab_cli_golden(NAME gcode.error_dxf_not_dxf
  ARGS gcode ../../data/dxf/not_a_dxf.dxf --segments EXIT 2
  STDOUT expected/empty.txt STDERR expected/errors/dxf_not_dxf.txt)
contourlab_cli_golden(NAME gcode.error_usage
  ARGS gcode programs/lines_arcs.ngc EXIT 2
  STDOUT expected/empty.txt STDERR expected/errors/usage.txt)
