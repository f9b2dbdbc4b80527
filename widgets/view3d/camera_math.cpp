#include "camera_math.h"

#include <algorithm>
#include <cmath>

namespace cl::gui::view3d {

namespace {
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3& a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? Vec3{a[0] / n, a[1] / n, a[2] / n} : Vec3{0, 0, -1};
}
// Right and true up of a view; a degenerate up (parallel to the view) falls back to
// another axis instead of producing NaNs.
void frame(const Vec3& dir, const Vec3& upHint, Vec3& right, Vec3& up) {
  Vec3 r = cross(dir, upHint);
  if (dot(r, r) < 1e-24) {
    r = cross(dir, std::abs(dir[2]) < 0.9 ? Vec3{0, 0, 1} : Vec3{0, 1, 0});
  }
  right = unit(r);
  up = unit(cross(right, dir));
}
}  // namespace

PresetAxes presetAxes(PathView3D::Preset p) {
  const double s = 1.0 / std::sqrt(3.0);
  switch (p) {
    case PathView3D::Preset::XY:  // from +Z: X right, Y up
      return {{0, 0, -1}, {0, 1, 0}};
    case PathView3D::Preset::XZ:  // from -Y: X right, Z up
      return {{0, 1, 0}, {0, 0, 1}};
    case PathView3D::Preset::YZ:  // from +X: Y right, Z up
      return {{-1, 0, 0}, {0, 0, 1}};
    case PathView3D::Preset::Isometric:  // from (+1, -1, +1), the usual south-east view
      break;
  }
  return {{-s, s, -s}, {0, 0, 1}};
}

Vec3 viewDirection(const CameraPose& pose) { return unit(sub(pose.focal, pose.position)); }

namespace {
// The box seen along dir: screen axes, centre and half extents (projected corners).
struct Projected {
  Vec3 dir, right, up, centre;
  double hw = 0, hh = 0, size = 1;
};
Projected project(const Vec3& dirIn, const Vec3& upHint, const Bounds& b) {
  Projected p;
  p.dir = unit(dirIn);
  frame(p.dir, upHint, p.right, p.up);
  p.centre = {(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner{b[(k & 1) ? 1 : 0], b[(k & 2) ? 3 : 2], b[(k & 4) ? 5 : 4]};
    const Vec3 q = sub(corner, p.centre);
    p.hw = std::max(p.hw, std::abs(dot(q, p.right)));
    p.hh = std::max(p.hh, std::abs(dot(q, p.up)));
  }
  const double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                                (b[5] - b[4]) * (b[5] - b[4]));
  p.size = diag > 0 ? diag : 1.0;
  return p;
}
CameraPose poseAt(const Projected& p, const Vec3& focal, double scale) {
  CameraPose pose;
  pose.focal = focal;
  // Parallel projection: the distance only has to keep the camera outside the box.
  const double d = 2 * p.size + std::sqrt(dot(sub(focal, p.centre), sub(focal, p.centre)));
  pose.position = {focal[0] - d * p.dir[0], focal[1] - d * p.dir[1], focal[2] - d * p.dir[2]};
  pose.up = p.up;
  pose.parallelScale = std::max({scale, 1e-6 * p.size, 1e-9});
  return pose;
}
}  // namespace

CameraPose fitPose(const Vec3& dir, const Vec3& upHint, const Bounds& b, double aspect,
                   double margin) {
  const Projected p = project(dir, upHint, b);
  aspect = aspect > 0 ? aspect : 1.0;
  return poseAt(p, p.centre, std::max(p.hh, p.hw / aspect) * margin);
}

CameraPose fitPoseInViewport(const Vec3& dir, const Vec3& upHint, const Bounds& b, int w, int h,
                             ViewportMargins m) {
  const Projected p = project(dir, upHint, b);
  const double W = std::max(w, 1), H = std::max(h, 1);
  const auto shrink = [](double& a, double& c, double total) {
    const double used = a + c, limit = 0.6 * total;
    if (used > limit) {
      a *= limit / used;
      c *= limit / used;
    }
  };
  shrink(m.left, m.right, W);
  shrink(m.bottom, m.top, H);
  // parallelScale is half the viewport height in mm; the box must fit the free part.
  const double scale =
      std::max(p.hh * H / (H - m.bottom - m.top), p.hw * H / (W - m.left - m.right));
  const double mmPerPx = 2 * scale / H;
  // Move the focal point so that the box centre sits in the middle of the free part.
  const double dx = (m.left - m.right) / 2 * mmPerPx, dy = (m.bottom - m.top) / 2 * mmPerPx;
  const Vec3 f{p.centre[0] - dx * p.right[0] - dy * p.up[0],
               p.centre[1] - dx * p.right[1] - dy * p.up[1],
               p.centre[2] - dx * p.right[2] - dy * p.up[2]};
  return poseAt(p, f, scale);
}

ViewWindow viewWindow(const CameraPose& pose, int widthPx, int heightPx) {
  ViewWindow w{};
  const Vec3 dir = viewDirection(pose);
  frame(dir, pose.up, w.right, w.up);
  w.center = pose.focal;
  const double h = std::max(heightPx, 1);
  const double aspect = static_cast<double>(std::max(widthPx, 1)) / h;
  w.halfHeight = pose.parallelScale;
  w.halfWidth = pose.parallelScale * aspect;
  w.mmPerPixel = 2 * pose.parallelScale / h;
  return w;
}

}  // namespace cl::gui::view3d
