# The neuro-contouring controller (seed 000): part of cl_control, listed in the
# contour-controller registry through neuro_entry.h.
target_sources(cl_control PRIVATE
  mlp.cpp
  neuro_inputs.cpp
  neuro_controller.cpp
  neuro_desc.cpp
  neuro_weights_io.cpp)
