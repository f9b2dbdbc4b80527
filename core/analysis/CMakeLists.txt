# Analysis of finished runs (issue 11.5, issue 14): circle fit, ISO 230-4 ballbar
# figures, minimum-zone circle, the two-direction diagnosis and the geometric
# machine errors of ground-truth runs. Below sim (needs only geometry), so that the
# simulation can apply the machine errors as a stage and the GUI, the CLI and
# reports can use the figures without Qt.
contourlab_area(cl_analysis
  SOURCES circle_fit.cpp min_zone.cpp ballbar.cpp machine_errors.cpp
  DEPS cl_geometry cl_util)
