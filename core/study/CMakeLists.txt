# Studies (issue 3): matrices of runs on top of a base scenario, metrics tables.
contourlab_area(cl_study
  SOURCES study_read.cpp study_run.cpp study_table.cpp calibrate.cpp
  DEPS cl_io cl_sim Threads::Threads)
