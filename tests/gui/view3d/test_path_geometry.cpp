// The data side of the 3-D view: magnification, bounds, bad input, decimation limits.
#include "colormap.h"
#include "path_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace v3 = cl::gui::view3d;
using cl::gui::View3DData;

namespace {

// A window so fine that decimation keeps everything that is not exactly collinear.
v3::ViewWindow fineWindow() {
  v3::ViewWindow w{};
  w.center = {0, 0, 0};
  w.right = {1, 0, 0};
  w.up = {0, 1, 0};
  w.halfWidth = 1e6;
  w.halfHeight = 1e6;
  w.mmPerPixel = 1e-12;
  return w;
}

View3DData zigzag() {
  View3DData d;
  for (int i = 0; i < 5; ++i) {
    const double x = i;
    d.reference.push_back({x, 0, 0});
    d.nearest.push_back({x, 0, 0});
    // Off the path by 0.01 mm in +y / -y in turn, and 0.002 mm in z.
    d.actual.push_back({x, (i % 2 == 0 ? 0.01 : -0.01), 0.002});
    d.error.push_back(std::sqrt(0.01 * 0.01 + 0.002 * 0.002));
  }
  return d;
}

}  // namespace

TEST(PathGeometry, MagnifiedPointIsNearestPlusMTimesErrorVector) {
  v3::PathGeometry g;
  g.setData(zigzag());
  g.setMagnification(100);
  v3::PolylineOut ref, act;
  g.decimate(fineWindow(), {}, ref, act);
  ASSERT_EQ(act.size(), 5U);
  for (int i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(act.xyz[3 * i], i);
    EXPECT_NEAR(act.xyz[3 * i + 1], (i % 2 == 0 ? 1.0 : -1.0), 1e-12);
    EXPECT_NEAR(act.xyz[3 * i + 2], 0.2, 1e-12);
    EXPECT_DOUBLE_EQ(act.value[i], std::sqrt(0.0001 + 0.000004));
  }
  // Bounds: x 0..4, y -1..1 (magnified), z 0..0.2 (reference at 0, tool at 0.2).
  const auto& b = g.bounds();
  EXPECT_DOUBLE_EQ(b[0], 0);
  EXPECT_DOUBLE_EQ(b[1], 4);
  EXPECT_NEAR(b[2], -1, 1e-12);
  EXPECT_NEAR(b[3], 1, 1e-12);
  EXPECT_NEAR(b[4], 0, 1e-12);
  EXPECT_NEAR(b[5], 0.2, 1e-12);
  // The reference polyline is collinear: its two ends.
  EXPECT_EQ(ref.size(), 2U);
}

TEST(PathGeometry, MagnificationIsClamped) {
  v3::PathGeometry g;
  g.setMagnification(0.5);
  EXPECT_EQ(g.magnification(), 1.0);
  g.setMagnification(1e9);
  EXPECT_EQ(g.magnification(), 10000.0);
  g.setMagnification(std::nan(""));
  EXPECT_EQ(g.magnification(), 1.0);
}

TEST(PathGeometry, FlatPathBoundsArePadded) {
  View3DData d;
  for (int i = 0; i <= 10; ++i) {
    d.reference.push_back({static_cast<double>(i), 0.5 * i, 0});
  }
  v3::PathGeometry g;
  g.setData(d);
  const auto& b = g.bounds();
  EXPECT_DOUBLE_EQ(b[1] - b[0], 10);
  EXPECT_DOUBLE_EQ(b[3] - b[2], 5);
  // z had zero extent: 2 % of the largest extent, centred on z = 0.
  EXPECT_NEAR(b[4], -0.1, 1e-12);
  EXPECT_NEAR(b[5], 0.1, 1e-12);
  EXPECT_EQ(g.samples(), 0U);
  EXPECT_FALSE(g.empty());
}

TEST(PathGeometry, NonFiniteTailIsDroppedAndMissingErrorRecomputed) {
  View3DData d = zigzag();
  d.error.clear();  // wrong length: recomputed as |actual - nearest|
  d.actual[3][0] = std::numeric_limits<double>::infinity();
  v3::PathGeometry g;
  g.setData(d);
  EXPECT_EQ(g.samples(), 3U);
  EXPECT_DOUBLE_EQ(g.errorMax(), std::sqrt(0.01 * 0.01 + 0.002 * 0.002));
}

TEST(PathGeometry, WithoutNearestTheToolPathIsDrawnAsIs) {
  View3DData d = zigzag();
  d.nearest.resize(2);  // wrong length: no error vector, no magnification possible
  v3::PathGeometry g;
  g.setData(d);
  g.setMagnification(1000);
  v3::PolylineOut ref, act;
  g.decimate(fineWindow(), {}, ref, act);
  ASSERT_EQ(act.size(), 5U);
  EXPECT_NEAR(act.xyz[1], 0.01, 1e-15);
}

TEST(PathGeometry, CoincidentSamplesAreMerged) {
  View3DData d;
  for (int i = 0; i < 4; ++i) {
    d.actual.push_back({0, 0, 0});
    d.error.push_back(0);
  }
  d.actual.push_back({1, 1, 0});
  d.error.push_back(0);
  v3::PathGeometry g;
  g.setData(d);
  v3::PolylineOut ref, act;
  g.decimate(fineWindow(), {}, ref, act);
  EXPECT_EQ(act.size(), 2U);
  EXPECT_EQ(ref.size(), 0U);
}

TEST(PathGeometry, OffScreenSamplesUseTheCoarseTolerance) {
  // A wavy line, half of it on screen: more points survive in the visible half.
  View3DData d;
  for (int i = 0; i <= 20000; ++i) {
    const double x = 0.001 * i;  // 0 ... 20 mm
    d.actual.push_back({x, 0.05 * std::sin(x * 3), 0});
    d.error.push_back(0);
  }
  v3::PathGeometry g;
  g.setData(d);
  v3::ViewWindow w{};
  w.center = {5, 0, 0};
  w.right = {1, 0, 0};
  w.up = {0, 1, 0};
  w.halfWidth = 5 / 1.3;  // with the default 1.3 margin: x in [0, 10] is "on screen"
  w.halfHeight = 5 / 1.3;
  w.mmPerPixel = 0.0005;
  v3::DecimationSettings s;
  v3::PolylineOut ref, act;
  g.decimate(w, s, ref, act);
  std::size_t on = 0, offs = 0;
  for (std::size_t i = 0; i < act.size(); ++i) {
    (act.xyz[3 * i] <= 10 ? on : offs) += 1;
  }
  EXPECT_GT(on, 2 * offs);
  EXPECT_GT(offs, 2U);
}

TEST(Colormap, EndsAndMiddle) {
  const auto lo = v3::errorColour(0), hi = v3::errorColour(1), mid = v3::errorColour(0.5);
  EXPECT_GT(lo.b, lo.r + 0.5);   // blue for no error
  EXPECT_GT(hi.r, hi.b + 0.5);   // red for the largest
  EXPECT_GT(mid.g, mid.r + 0.3); // green half way
  EXPECT_DOUBLE_EQ(v3::errorColour(-3).b, lo.b);
  EXPECT_DOUBLE_EQ(v3::errorColour(7).r, hi.r);
}
