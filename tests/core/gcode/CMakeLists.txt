contourlab_core_test(test_gcode
  SOURCES
    test_block.cpp
    test_csv.cpp
    test_cycles.cpp
    test_dxf.cpp
    test_expr.cpp
    test_flow.cpp
    test_hostile.cpp
    test_linuxcnc.cpp
    test_modal.cpp
    test_motion.cpp
    test_path.cpp
  LIBS cl_gcode)

# The hostile-input tests once more under a time limit: before their fixes they
# crashed or ran for minutes (super-linear parsers, unbounded adaptive loops).
add_test(NAME gcode.hostile_in_time COMMAND test_gcode --gtest_filter=Hostile.*)
set_tests_properties(gcode.hostile_in_time PROPERTIES TIMEOUT 60 LABELS core)
