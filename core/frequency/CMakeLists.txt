# Each axis's discrete control loop analysed exactly (Bode, margins, K_v), its
# response measured on the simulator, relay autotune. docs/tuning.md.
find_package(Eigen3 REQUIRED)
contourlab_area(cl_frequency
  SOURCES loop.cpp
  DEPS cl_io cl_sim cl_control cl_plant cl_util)
