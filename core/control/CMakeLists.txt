# Controllers. Per-axis: P / PD / PID (pid.cpp) and their table. Contour
# controllers on top of them (contour_registry.cpp): CCC, VG-CCC and CEC (issue 3)
# and the neuro-contouring controller (neuro/, seed 000), which adds its own sources.
contourlab_area(cl_control
  SOURCES
    pid.cpp
    axis_controller_table.cpp
    contour_registry.cpp
    contour_common.cpp
    ccc.cpp
    vgccc.cpp
    cec.cpp
  DEPS cl_estimate cl_util)
add_subdirectory(neuro)
