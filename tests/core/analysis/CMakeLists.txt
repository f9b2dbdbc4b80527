contourlab_core_test(test_analysis
  SOURCES
    test_circle_fit.cpp
    test_min_zone.cpp
    test_ballbar_diagnosis.cpp
  LIBS cl_analysis)
