contourlab_core_test(test_frequency
  SOURCES test_loop.cpp test_measure.cpp
  LIBS cl_frequency)
