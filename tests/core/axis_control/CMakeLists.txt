contourlab_core_test(test_axis_control
  SOURCES test_pid.cpp test_pid_params.cpp
  LIBS cl_control cl_plant)
