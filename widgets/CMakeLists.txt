# contourlab_widgets: Qt panels and views (depends on the core). The GUI helper
# owns this file; the 3-D view lives in view3d/ as its own library
# (contourlab_view3d) so that VTK is compiled in one place only.
if(CONTOURLAB_BUILD_VTK)
  add_subdirectory(view3d)
endif()
