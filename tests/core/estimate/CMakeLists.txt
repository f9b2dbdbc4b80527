contourlab_core_test(test_estimate
  SOURCES
    test_registry.cpp
    test_line_exactness.cpp
    test_circle_models.cpp
    test_seed002_fig6.cpp
    test_knot_point.cpp
    test_parametric.cpp
    test_velocity.cpp
  LIBS cl_estimate)
