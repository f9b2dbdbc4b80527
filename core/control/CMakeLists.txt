# Controllers. Per-axis: P / PD / PID (pid.cpp) and their table. Contour controllers
# (CCC, VG-CCC, CEC, neuro) join this library: add their sources to the list and
# cl_estimate to DEPS.
contourlab_area(cl_control
  SOURCES
    pid.cpp
    axis_controller_table.cpp
  DEPS cl_util)
