contourlab_core_test(test_frequency
  SOURCES test_loop.cpp test_measure.cpp test_autotune.cpp
  LIBS cl_frequency)
