contourlab_core_test(test_neuro
  SOURCES test_mlp.cpp test_neuro_controller.cpp test_neuro_weights.cpp test_neuro_sim.cpp
  LIBS cl_control cl_sim cl_io)
# Its own executable: it replaces malloc to count allocations.
contourlab_core_test(test_neuro_alloc SOURCES test_neuro_alloc.cpp LIBS cl_control)
