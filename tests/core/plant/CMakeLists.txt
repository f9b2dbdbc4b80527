contourlab_core_test(test_plant
  SOURCES
    test_type1.cpp
    test_mass_friction.cpp
    test_second_order.cpp
    test_t_independence.cpp
    test_imperfections.cpp
    test_plant_table.cpp
    test_closed_loop.cpp
    test_friction_reference.cpp
  LIBS cl_plant cl_control)
