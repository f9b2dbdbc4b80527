# The optimiser on the contour error of a tuning set (NLopt). docs/tuning.md.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
contourlab_area(cl_tune
  SOURCES variables.cpp loop_figures.cpp tune_read.cpp evaluate.cpp optimise.cpp tune_report.cpp
  DEPS cl_frequency cl_study cl_io cl_sim Threads::Threads
  PRIVATE_DEPS PkgConfig::NLOPT)
