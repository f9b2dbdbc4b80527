# contourlab_view3d: the VTK 3-D view of reference and actual paths (issue 8).
# Debian's VTK Qt module is built for Qt 5, so the view is a Qt 6 QOpenGLWidget that
# lets VTK render into its context (PLATFORM.md, "VTK with Qt 6"). VTK headers are
# seen by scene.cpp and path_view_3d.cpp only; the public header is Qt-only.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets)
# Debian's VTK package needs MPI's C component found first, or it fails on VTK::mpi.
find_package(MPI COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel
  FiltersCore
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation RenderingUI
  InteractionStyle)

add_library(contourlab_view3d STATIC
  path_view_3d.h path_view_3d.cpp
  gl_view.h gl_view.cpp
  scene.h scene.cpp
  path_geometry.h path_geometry.cpp
  camera_math.h camera_math.cpp
  decimate.h decimate.cpp
  colormap.h colormap.cpp)
set_target_properties(contourlab_view3d PROPERTIES AUTOMOC ON)
# Users include "view3d/path_view_3d.h" (from widgets/) or "path_view_3d.h".
target_include_directories(contourlab_view3d PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(contourlab_view3d
  PUBLIC Qt6::Widgets
  PRIVATE Qt6::OpenGL Qt6::OpenGLWidgets ${VTK_LIBRARIES})
contourlab_warnings(contourlab_view3d)
vtk_module_autoinit(TARGETS contourlab_view3d MODULES ${VTK_LIBRARIES})
