# Recorded machine data (SPEC section 10): capture reader, analysis of a capture
# like a simulated run, plant identification, gains export.
find_package(Eigen3 REQUIRED)
contourlab_area(cl_capture
  SOURCES capture_reader.cpp capture_file.cpp analyse.cpp identify.cpp export_gains.cpp
  DEPS cl_io cl_sim cl_estimate cl_control cl_plant cl_geometry cl_util)
