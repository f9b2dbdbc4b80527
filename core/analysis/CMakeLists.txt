# Analysis of finished runs (issue 11.5, issue 14): circle fit, ISO 230-4 ballbar
# figures, minimum-zone circle and the two-direction diagnosis. Below sim (needs
# only geometry), so that the GUI, the CLI and reports can use them without Qt.
contourlab_area(cl_analysis
  SOURCES circle_fit.cpp min_zone.cpp ballbar.cpp
  DEPS cl_geometry cl_util)
