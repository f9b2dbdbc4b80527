# core/cutting has no sources yet. When it does, replace this with e.g.
#   contourlab_area(cl_cutting SOURCES a.cpp b.cpp DEPS cl_util)
