contourlab_core_test(test_frequency
  SOURCES test_loop.cpp
  LIBS cl_frequency)
