contourlab_area(cl_motion
  SOURCES feed_profile.cpp interpolator.cpp
  DEPS cl_geometry cl_util)
