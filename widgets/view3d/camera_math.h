// Camera poses of the 3-D view as plain numbers: the four presets, framing a bounding
// box, and the screen window used to pick decimation tolerances. No VTK here, so the
// geometry is tested without a display; scene.cpp copies poses into a vtkCamera.
#pragma once

#include "path_view_3d.h"

#include <array>

namespace cl::gui::view3d {

using Vec3 = std::array<double, 3>;
using Bounds = std::array<double, 6>;  // xmin xmax ymin ymax zmin zmax

// A parallel-projection camera: parallelScale is half the visible height in mm.
struct CameraPose {
  Vec3 position{0, 0, 1};
  Vec3 focal{0, 0, 0};
  Vec3 up{0, 1, 0};
  double parallelScale = 1.0;
};

// Direction of projection (camera towards focal point) and view-up of a preset.
struct PresetAxes {
  Vec3 dir;
  Vec3 up;
};
PresetAxes presetAxes(PathView3D::Preset p);

// Looks along `dir` with `up` at the centre of `b`, scaled so that the box projected on
// the screen fits a viewport of width/height `aspect` with `margin` (1 = tight).
CameraPose fitPose(const Vec3& dir, const Vec3& up, const Bounds& b, double aspect,
                   double margin);

// Room kept free around the data in a viewport, in pixels (axis labels, scalar bar).
struct ViewportMargins {
  double left = 0, right = 0, bottom = 0, top = 0;
};
// Like fitPose, for a viewport of w x h pixels whose margins stay free: the box fills
// the rest and is centred in it. Margins are shrunk when they would leave less than
// 40 % of the viewport to the data.
CameraPose fitPoseInViewport(const Vec3& dir, const Vec3& up, const Bounds& b, int w, int h,
                             ViewportMargins m);

// Unit direction of projection of a pose.
Vec3 viewDirection(const CameraPose& pose);

// What part of space a pose shows on a viewport of w x h pixels.
struct ViewWindow {
  Vec3 center;         // focal point
  Vec3 right;          // unit, screen x
  Vec3 up;             // unit, screen y (orthogonal to the view direction)
  double halfWidth;    // mm
  double halfHeight;   // mm
  double mmPerPixel;   // size of one pixel in the focal plane
};
ViewWindow viewWindow(const CameraPose& pose, int widthPx, int heightPx);

}  // namespace cl::gui::view3d
