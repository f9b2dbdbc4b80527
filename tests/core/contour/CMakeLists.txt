contourlab_core_test(test_contour
  SOURCES test_contour_table.cpp test_contour_units.cpp test_contour_sim.cpp
  LIBS cl_control cl_sim cl_io)
