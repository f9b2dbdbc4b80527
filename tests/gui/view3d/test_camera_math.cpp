// Presets, framing and the screen window of the 3-D view camera.
#include "camera_math.h"

#include <gtest/gtest.h>

#include <cmath>

namespace v3 = cl::gui::view3d;
using Preset = cl::gui::PathView3D::Preset;

namespace {
double dot(const v3::Vec3& a, const v3::Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
v3::Vec3 cross(const v3::Vec3& a, const v3::Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
}  // namespace

TEST(CameraMath, PresetsShowTheNamedPlane) {
  // Screen right and up of each plane view are the plane's axes, in order.
  struct Case {
    Preset p;
    v3::Vec3 right, up;
  };
  for (const Case& c : {Case{Preset::XY, {1, 0, 0}, {0, 1, 0}}, Case{Preset::XZ, {1, 0, 0}, {0, 0, 1}},
                        Case{Preset::YZ, {0, 1, 0}, {0, 0, 1}}}) {
    const auto a = v3::presetAxes(c.p);
    const auto right = cross(a.dir, a.up);
    for (int k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(right[k], c.right[k]);
      EXPECT_DOUBLE_EQ(a.up[k], c.up[k]);
    }
  }
  // Isometric: equal angles with the three axes, looking down.
  const auto iso = v3::presetAxes(Preset::Isometric);
  EXPECT_NEAR(std::abs(iso.dir[0]), 1 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(std::abs(iso.dir[1]), 1 / std::sqrt(3.0), 1e-15);
  EXPECT_LT(iso.dir[2], 0);
}

TEST(CameraMath, FitFramesTheBoxExactly) {
  const v3::Bounds b{-10, 30, 0, 10, -2, 2};
  // XY view, viewport twice as wide as high: x extent 40 needs half-width 20, i.e. a
  // half-height of 10; y extent 10 needs only 5.
  const auto xy = v3::presetAxes(Preset::XY);
  const auto p = v3::fitPose(xy.dir, xy.up, b, 2.0, 1.0);
  EXPECT_DOUBLE_EQ(p.parallelScale, 10.0);
  EXPECT_DOUBLE_EQ(p.focal[0], 10);
  EXPECT_DOUBLE_EQ(p.focal[1], 5);
  EXPECT_DOUBLE_EQ(p.focal[2], 0);
  EXPECT_GT(p.position[2], b[5]);  // the camera is above the box
  // Square viewport: now x limits, half-height 20; margin scales it.
  EXPECT_NEAR(v3::fitPose(xy.dir, xy.up, b, 1.0, 1.1).parallelScale, 22.0, 1e-12);
  // Isometric: every corner projects inside the window, one touches its edge.
  const auto iso = v3::presetAxes(Preset::Isometric);
  const auto q = v3::fitPose(iso.dir, iso.up, b, 1.5, 1.0);
  const auto w = v3::viewWindow(q, 1500, 1000);
  double worst = 0;
  for (int k = 0; k < 8; ++k) {
    const v3::Vec3 c{b[(k & 1) ? 1 : 0] - q.focal[0], b[(k & 2) ? 3 : 2] - q.focal[1],
                     b[(k & 4) ? 5 : 4] - q.focal[2]};
    worst = std::max({worst, std::abs(dot(c, w.right)) / w.halfWidth,
                      std::abs(dot(c, w.up)) / w.halfHeight});
  }
  EXPECT_NEAR(worst, 1.0, 1e-12);
}

TEST(CameraMath, ViewWindowPixelSize) {
  v3::CameraPose p;
  p.position = {0, 0, 10};
  p.focal = {0, 0, 0};
  p.up = {0, 1, 0};
  p.parallelScale = 5;
  const auto w = v3::viewWindow(p, 800, 500);
  EXPECT_DOUBLE_EQ(w.mmPerPixel, 10.0 / 500);
  EXPECT_DOUBLE_EQ(w.halfHeight, 5);
  EXPECT_DOUBLE_EQ(w.halfWidth, 8);
  EXPECT_DOUBLE_EQ(w.right[0], 1);
  EXPECT_DOUBLE_EQ(w.up[1], 1);
}

TEST(CameraMath, UpParallelToViewFallsBack) {
  const auto p = v3::fitPose({0, 0, -1}, {0, 0, 1}, {0, 1, 0, 1, 0, 1}, 1.0, 1.0);
  EXPECT_NEAR(dot(p.up, p.up), 1.0, 1e-12);
  EXPECT_NEAR(dot(p.up, v3::viewDirection(p)), 0.0, 1e-12);
}

TEST(CameraMath, FitInViewportKeepsMarginsFree) {
  // XY view of a 20 x 10 box in 1000 x 600 px with 100 px left, 200 px right, 60 px
  // bottom, 40 px top free: 700 x 500 px remain. Width limits: 20 mm over 700 px.
  const v3::Bounds b{0, 20, 0, 10, 0, 1};
  const auto xy = v3::presetAxes(Preset::XY);
  v3::ViewportMargins m;
  m.left = 100;
  m.right = 200;
  m.bottom = 60;
  m.top = 40;
  const auto p = v3::fitPoseInViewport(xy.dir, xy.up, b, 1000, 600, m);
  const double mmPerPx = 20.0 / 700;
  EXPECT_NEAR(p.parallelScale, 300 * mmPerPx, 1e-12);
  // The box centre (10, 5) sits in the middle of the free part: 50 px left of the
  // viewport centre ((100 - 200) / 2) and 10 px above it ((60 - 40) / 2).
  EXPECT_NEAR(p.focal[0], 10 + 50 * mmPerPx, 1e-12);
  EXPECT_NEAR(p.focal[1], 5 - 10 * mmPerPx, 1e-12);
  // Margins that would eat the viewport are scaled down to 60 % of it.
  m.left = 900;
  m.right = 900;
  const auto q = v3::fitPoseInViewport(xy.dir, xy.up, b, 1000, 600, m);
  EXPECT_NEAR(q.parallelScale, 10 * 600 / 400.0, 1e-12);
}
