contourlab_core_test(test_cutting
  SOURCES
    test_end_mill.cpp
    test_identify.cpp
    test_test_data.cpp
    test_lms.cpp
    test_mlp.cpp
    test_holdout.cpp
    test_disturbance.cpp
    alloc_counter.cpp
  LIBS cl_cutting)
