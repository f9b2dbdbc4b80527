contourlab_core_test(test_gcode
  SOURCES
    test_block.cpp
    test_csv.cpp
    test_cycles.cpp
    test_dxf.cpp
    test_expr.cpp
    test_flow.cpp
    test_modal.cpp
    test_motion.cpp
    test_path.cpp
  LIBS cl_gcode)
