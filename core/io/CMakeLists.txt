contourlab_area(cl_io
  SOURCES scenario_read.cpp scenario_write.cpp results_io.cpp
  DEPS cl_sim cl_plant cl_control cl_estimate cl_cutting cl_geometry cl_util)
