// The VTK scene of the 3-D view, behind a pimpl so that only scene.cpp and
// path_view_3d.cpp see VTK headers. The data objects, the tube filter, the lookup
// tables and the camera are shared; each render window (the on-screen widget, the
// off-screen context of renderImage) gets its own renderer, mappers and actors,
// because GPU buffers belong to one OpenGL context.
#pragma once

#include "camera_math.h"
#include "path_geometry.h"

#include <cstddef>
#include <memory>

class vtkRenderWindow;

namespace cl::gui::view3d {

class Scene {
 public:
  Scene();
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  void attach(vtkRenderWindow* win);
  void detach(vtkRenderWindow* win);

  // New decimated geometry (arrays inside VTK are reused, only their length changes).
  void setGeometry(const PolylineOut& ref, const PolylineOut& act, double tubeRadius);
  void setTubeRadius(double r);
  // Colour scale 0 ... maxMm; the scalar bar shows mm or µm.
  void setErrorScale(double maxMm, bool micrometres);
  // Box of the axes and grid.
  void setBounds(const Bounds& b);

  CameraPose pose() const;
  void setPose(const CameraPose& p);
  // Call right before rendering: the clipping range follows the data.
  void prepareRender();

  std::size_t tubeInputPoints() const;
  std::size_t referencePoints() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace cl::gui::view3d
