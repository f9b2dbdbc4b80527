contourlab_core_test(test_tune
  SOURCES test_tune_read.cpp test_tune_eval.cpp test_tune_acceptance.cpp test_tune_ranks.cpp
  LIBS cl_tune)
