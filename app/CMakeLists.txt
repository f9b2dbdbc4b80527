add_subdirectory(cli)
if(CONTOURLAB_BUILD_GUI)
  add_subdirectory(gui)
endif()
