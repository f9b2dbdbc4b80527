# Circular tests as runs (path type circular_test): per-direction arc runs through
# simulate() and their analysis, ballbar.json. Above io and sim (an area of its own, so that analysis stays below sim).
contourlab_area(cl_ballbar
  SOURCES circular_test.cpp
  DEPS cl_analysis cl_io cl_sim)
