contourlab_core_test(test_analysis
  SOURCES
    test_circle_fit.cpp
  LIBS cl_analysis)
