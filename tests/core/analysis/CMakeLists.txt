contourlab_core_test(test_analysis
  SOURCES
    test_circle_fit.cpp
    test_min_zone.cpp
    test_ballbar_diagnosis.cpp
  LIBS cl_analysis)

# Circular tests run through simulate(): ground truth against the shipped presets.
contourlab_core_test(test_ballbar_truth
  SOURCES
    test_ground_truth.cpp
  LIBS cl_ballbar)
