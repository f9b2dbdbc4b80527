contourlab_core_test(test_sim
  SOURCES test_analytic_laws.cpp test_scenario_io.cpp test_interpolator.cpp test_simulation.cpp test_validate.cpp
  LIBS cl_io cl_sim)
