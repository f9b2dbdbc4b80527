# Tests that need an X server (OpenGL / VTK, full-window screenshots). They carry the
# ctest label "display"; packaging/test.sh runs them under xvfb-run.
# Every subfolder with a CMakeLists.txt is added.
file(GLOB parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(p ${parts})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${p} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${p}/CMakeLists.txt)
    add_subdirectory(${p})
  endif()
endforeach()
