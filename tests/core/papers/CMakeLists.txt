contourlab_core_test(test_papers
  SOURCES test_paper_presets.cpp test_paper_rankings.cpp test_calibration.cpp
  LIBS cl_study cl_io cl_sim)
