contourlab_core_test(test_sim
  SOURCES test_analytic_laws.cpp test_scenario_io.cpp test_interpolator.cpp test_simulation.cpp test_stages.cpp test_validate.cpp
          test_run_budget.cpp test_number_format.cpp
  LIBS cl_io cl_sim)
