# core/motion has no sources yet. When it does, replace this with e.g.
#   contourlab_area(cl_motion SOURCES a.cpp b.cpp DEPS cl_util)
