# End-milling cutting forces (seed 003): force model, identification, LMS A/B and
# neural-network coefficient models, hold-out studies, the simulation disturbance.
contourlab_area(cl_cutting
  SOURCES
    end_mill.cpp
    identify.cpp
    test_data.cpp
    coefficient_model.cpp
    lms.cpp
    mlp.cpp
    mlp_io.cpp
    lee1998.cpp
    holdout.cpp
    cutting_disturbance.cpp
  DEPS cl_util Eigen3::Eigen)
