// Arcs (R and I/J/K, every plane, P turns, helices, LinuxCNC's tolerance) and
// splines (G5, G5.1, G5.2/G5.3), checked against hand-computed geometry.
#include <cmath>
#include <numbers>

#include "gcode/path_build.h"
#include "gcode/spline_math.h"
#include "gcode_test_util.h"

namespace cl::gcode {
namespace {

using testing::err;
using testing::near3;
using testing::run;
constexpr double kPi = std::numbers::pi;

const Move& only(const Program& p, MoveKind k) {
  for (const Move& m : p.moves)
    if (m.kind == k) return m;
  throw std::runtime_error("no such move");
}

TEST(Arcs, CentreFormatXY) {
  Program p = run("G0 X10 Y0\nF60\nG3 X0 Y10 I-10 J0\nG0 X10 Y0\nG2 X0 Y10 I-10 J0\n");
  const Move& ccw = p.moves[1];
  EXPECT_EQ(ccw.kind, MoveKind::Arc);
  EXPECT_TRUE(ccw.ccw);
  EXPECT_TRUE(near3(ccw.center, Vec3(0, 0, 0)));
  EXPECT_DOUBLE_EQ(ccw.radius, 10.0);
  EXPECT_NEAR(ccw.sweep, kPi / 2, 1e-12);
  const Move& cw = p.moves[3];
  EXPECT_FALSE(cw.ccw);
  EXPECT_NEAR(cw.sweep, -1.5 * kPi, 1e-12);  // clockwise the long way round
  EXPECT_DOUBLE_EQ(cw.feed, 1.0);
}

TEST(Arcs, RadiusFormatPicksTheSide) {
  double R = 5 * std::sqrt(2.0);
  auto arcFor = [&](const std::string& code, double r) {
    return run("F60\n" + code + " X10 Y0 R" + std::to_string(r) + "\n").moves.back();
  };
  Move a = arcFor("G3", R);  // counter-clockwise, the short way: centre left of the chord
  EXPECT_TRUE(near3(a.center, Vec3(5, 5, 0), 1e-5));
  EXPECT_NEAR(a.sweep, kPi / 2, 1e-6);
  Move b = arcFor("G3", -R);  // R < 0: the long way, centre on the other side
  EXPECT_TRUE(near3(b.center, Vec3(5, -5, 0), 1e-5));
  EXPECT_NEAR(b.sweep, 1.5 * kPi, 1e-6);
  Move c = arcFor("G2", R);
  EXPECT_TRUE(near3(c.center, Vec3(5, -5, 0), 1e-5));
  EXPECT_NEAR(c.sweep, -kPi / 2, 1e-6);
  Move d = arcFor("G2", 5.0);  // a half circle
  EXPECT_TRUE(near3(d.center, Vec3(5, 0, 0), 1e-12));
  EXPECT_NEAR(d.sweep, -kPi, 1e-12);
}

TEST(Arcs, FullCirclesAndHelices) {
  Program p = run("G0 X10 Y0\nF60\nG2 I-10 J0 P2\nG3 X10 Y0 Z-5 I-10 P3\n");
  const Move& circle = p.moves[1];
  EXPECT_EQ(circle.turns, 2);
  EXPECT_NEAR(circle.sweep, -4 * kPi, 1e-12);
  EXPECT_TRUE(near3(circle.to, circle.from));
  const Move& helix = p.moves[2];
  EXPECT_NEAR(helix.sweep, 6 * kPi, 1e-12);
  EXPECT_TRUE(near3(helix.center, Vec3(0, 0, 0)));
  EXPECT_TRUE(near3(helix.to, Vec3(10, 0, -5)));
}

TEST(Arcs, OtherPlanes) {
  // G18: the arc axes are Z then X; G3 turns from +Z toward +X (about +Y).
  Program zx = run("G18 G0 X0 Y3 Z10\nF60\nG3 X10 Z0 I0 K-10\n");
  const Move& a = zx.moves[1];
  EXPECT_EQ(a.plane, Plane::ZX);
  EXPECT_TRUE(near3(a.center, Vec3(0, 3, 0)));
  EXPECT_NEAR(a.sweep, kPi / 2, 1e-12);
  // G19: axes Y then Z; G2 from +Y to +Z is three quarters clockwise about +X.
  Program yz = run("G19 G0 X2 Y10 Z0\nF60\nG2 Y0 Z10 J-10 K0\n");
  const Move& b = yz.moves[1];
  EXPECT_EQ(b.plane, Plane::YZ);
  EXPECT_TRUE(near3(b.center, Vec3(2, 0, 0)));
  EXPECT_NEAR(b.sweep, -1.5 * kPi, 1e-12);
  // A helix in G19 rises along X.
  Program h = run("G19 G0 X0 Y10 Z0\nF60\nG3 X4 Y10 Z0 J-10 P2\n");
  EXPECT_NEAR(h.moves[1].sweep, 4 * kPi, 1e-12);
  EXPECT_TRUE(near3(h.moves[1].to, Vec3(4, 10, 0)));
}

TEST(Arcs, CentreModesAndIncrements) {
  Program abs = run("G90.1 G0 X10 Y5\nF60\nG3 X5 Y10 I5 J5\n");
  EXPECT_TRUE(near3(abs.moves[1].center, Vec3(5, 5, 0)));
  EXPECT_NEAR(abs.moves[1].sweep, kPi / 2, 1e-12);
  Program inc = run("G0 X10 Y0\nF60\nG91 G3 X-10 Y10 I-10 J0\n");
  EXPECT_TRUE(near3(inc.moves[1].to, Vec3(0, 10, 0)));
  EXPECT_TRUE(near3(inc.moves[1].center, Vec3(0, 0, 0)));
  EXPECT_EQ(err("G90.1 G0 X10 Y5\nF60\nG3 X5 Y10 I5\n"),
            "error: p.ngc:3:1: J word missing in an absolute-centre arc (G90.1)");
}

TEST(Arcs, LinuxCncTolerance) {
  // LinuxCNC (interp_arc.cc) refuses an I/J/K arc only when the radii differ by
  // more than 100 x 0.028284 mm (2 * 0.01 * sqrt 2), or by more than 0.028284 mm
  // AND more than 0.1 % of the radius. Everything else runs, as a spiral about the
  // programmed centre.
  Program ok = run("G0 X100 Y0\nF60\nG3 X0 Y100.025 I-100 J0\n");
  const Move& m = ok.moves[1];
  EXPECT_TRUE(near3(m.center, Vec3(0, 0, 0)));  // the programmed centre, not moved
  EXPECT_DOUBLE_EQ(m.radius, 100.0);
  EXPECT_NEAR(m.radiusEnd, 100.025, 1e-9);
  // 0.03 mm is beyond the absolute tolerance but only 0.03 % of the radius: runs.
  EXPECT_NEAR(run("G0 X100 Y0\nF60\nG3 X0 Y100.03 I-100 J0\n").moves[1].radiusEnd, 100.03, 1e-9);
  // 0.011 mm on a 10 mm arc is 0.11 %, but within 0.0283 mm: runs (it was refused).
  EXPECT_EQ(run("G0 X10 Y0\nF60\nG3 X0 Y10.011 I-10\n").moves.size(), 2u);
  // A CAM program's tiny arc rounded to 4 decimals: r 0.0298 vs 0.0299 mm.
  EXPECT_EQ(run("G0 X0.0298 Y0\nF60\nG3 X0 Y0.0299 I-0.0298 J0\n").moves.size(), 2u);
  // Both conditions: 0.03 mm and 0.3 %.
  EXPECT_EQ(err("G0 X10 Y0\nF60\nG3 X0 Y10.03 I-10\n"),
            "error: p.ngc:3:1: G3 end point is not on the arc: radius 10.0000 at the start, 10.0300 at the end "
            "(mm); LinuxCNC allows 0.0283 mm or 0.1 % of the radius, and never more than 2.8284");
  // 100 x the tolerance is the hard limit even where 0.1 % is more: R 3000.
  EXPECT_EQ(run("G0 X3000 Y0\nF60\nG3 X0 Y3002.8 I-3000\n").moves.size(), 2u);
  EXPECT_EQ(err("G0 X3000 Y0\nF60\nG3 X0 Y3002.9 I-3000\n"),
            "error: p.ngc:3:1: G3 end point is not on the arc: radius 3000.0000 at the start, 3002.9000 at the end "
            "(mm); LinuxCNC allows 0.0283 mm or 0.1 % of the radius, and never more than 2.8284");
  // inch: 0.0028284 inch.
  EXPECT_EQ(run("G20 G0 X10 Y0\nF60\nG3 X0 Y10.003 I-10\n").moves.size(), 2u);  // 0.03 %
  EXPECT_EQ(err("G20 G0 X1 Y0\nF60\nG2 X0 Y-1.003 I-1\n"),
            "error: p.ngc:3:1: G2 end point is not on the arc: radius 1.0000 at the start, 1.0030 at the end "
            "(inch); LinuxCNC allows 0.0028 inch or 0.1 % of the radius, and never more than 0.2828");
}

// The accepted arc is LinuxCNC's spiral: about the programmed centre the radius
// changes linearly with the angle, so the path passes through both programmed
// points and, halfway round, is at the mean radius.
TEST(Arcs, MismatchedRadiiMakeASpiral) {
  Program p = run("G0 X10 Y0\nF60\nG3 X0 Y10.02 I-10 J0\n");
  auto path = buildPath(p, {});
  EXPECT_TRUE(near3(path->start(), Vec3(10, 0, 0)));
  EXPECT_TRUE(near3(path->end(), Vec3(0, 10.02, 0)));
  const double q = 3.14159265358979323846 / 4;
  Vec3 mid = path->point(0.5);  // the one piece: u = 0.5 is half the angle
  EXPECT_NEAR(mid.norm(), 10.01, 1e-12);
  EXPECT_NEAR(std::atan2(mid.y(), mid.x()), q, 1e-12);
  // Length: the integral of sqrt(r^2 + k^2) over the quarter turn, k = 0.02 / (pi/2):
  // (pi/2) * 10.01 (the mean radius) plus k^2 / (2 r) * (pi/2) = 1.3e-5 mm.
  const double k = 0.02 / (2 * q);
  EXPECT_NEAR(path->length(), 2 * q * 10.01 + k * k / (2 * 10.01) * 2 * q, 1e-8);
  // A point at radius 10.01 + 0.1 at 45 degrees is 0.1 mm from the spiral.
  Vec3 out(10.11 * std::cos(q), 10.11 * std::sin(q), 0.0);
  EXPECT_NEAR(path->nearest(out).distance, 0.1, 1e-6);
  // The segment JSON shows both radii.
  EXPECT_EQ(p.moves[1].radiusEnd, Vec3(0, 10.02, 0).norm());
}

TEST(Arcs, Errors) {
  EXPECT_EQ(err("F60\nG2 X1\n"), "error: p.ngc:2:1: G2 needs a centre (I, J, K) or a radius (R)");
  EXPECT_EQ(err("F60\nG2 X1 I1 R1\n"), "error: p.ngc:2:10: an arc cannot have both R and I/J/K");
  EXPECT_EQ(err("F60\nG2 X1 I1 K1\n"), "error: p.ngc:2:10: K word in a G17 arc (XY plane)");
  EXPECT_EQ(err("F60\nG18 G2 X1 J1\n"), "error: p.ngc:2:11: J word in a G18 arc (XZ plane)");
  EXPECT_EQ(err("F60\nG2 R5\n"), "error: p.ngc:2:1: G2 with R needs an end point: X or Y in G17");
  EXPECT_EQ(err("F60\nG2 X0 Y0 R5\n"), "error: p.ngc:2:10: an R arc cannot end where it starts (use I/J/K for a full circle)");
  EXPECT_EQ(err("F60\nG2 X10 R4\n"),
            "error: p.ngc:2:8: arc radius R = 4.0000 mm is too small to reach the end point (half the chord is 5.0000)");
  EXPECT_EQ(err("F60\nG2 X0 I0 J0\n"), "error: p.ngc:2:1: G2: zero-radius arc");
  EXPECT_EQ(err("F60\nG3 I5 P0\n"), "error: p.ngc:2:7: P (the number of turns) must be a whole number from 1 to 65535");
  EXPECT_EQ(err("G3 X1 Y1 R1\n"), "error: p.ngc:1:1: G3 with zero feed rate (no F word yet)");
}

TEST(Arcs, InverseTimeFeed) {
  Program p = run("G93 G0 X10 Y0\nG3 X-10 Y0 I-10 J0 F1\n");
  EXPECT_NEAR(p.moves[1].feed, 10 * kPi / 60.0, 1e-12);  // half a circle in one minute
}

TEST(Splines, CubicG5AndItsContinuation) {
  Program p = run("G0 X0 Y0\nF60\nG5 I1 J2 P-1 Q2 X4 Y0\nG5 P-1 Q-2 X8 Y0\n");
  ASSERT_EQ(p.splines.size(), 2u);
  const Spline& a = p.splines[0];
  EXPECT_EQ(a.degree, 3);
  ASSERT_EQ(a.points.size(), 4u);
  EXPECT_TRUE(near3(a.points[1], Vec3(1, 2, 0)));
  EXPECT_TRUE(near3(a.points[2], Vec3(3, 2, 0)));
  const Spline& b = p.splines[1];
  EXPECT_TRUE(near3(b.points[1], Vec3(5, -2, 0)));  // mirrors the previous second control point
  EXPECT_TRUE(near3(b.points[2], Vec3(7, -2, 0)));
  // Bezier midpoint (P0 + 3 P1 + 3 P2 + P3) / 8
  EXPECT_TRUE(near3(splinePoint(a, 0.5), Vec3(2, 1.5, 0)));
  EXPECT_EQ(err("F60\nG5 P1 Q1 X4 Y0\n"), "error: p.ngc:2:1: G5 without I and J must follow another G5");
  EXPECT_EQ(err("F60\nG5 I1 J1 X4 Y0\n"), "error: p.ngc:2:1: G5 needs P and Q (the second control point, relative to the end)");
  EXPECT_EQ(err("F60\nG18 G5 I1 J1 P1 Q1 X4\n"), "error: p.ngc:2:5: G5 splines need the XY plane (G17)");
}

TEST(Splines, QuadraticG51) {
  Program p = run("G0 X0 Y0\nF60\nG5.1 X4 Y0 I2 J2\n");
  const Spline& s = p.splines[0];
  EXPECT_EQ(s.degree, 2);
  EXPECT_TRUE(near3(splinePoint(s, 0.5), Vec3(2, 1, 0)));
  EXPECT_EQ(err("F60\nG5.1 X4 I2\n"), "error: p.ngc:2:1: G5.1 needs both I and J");
}

TEST(Splines, NurbsG52) {
  Program p = run("G0 X0 Y0\nF60\nG5.2 X0 Y1 P1 L3\nX2 Y2 P1\nX2 Y0 P1\nX0 Y0 P2\nG5.3\nG1 X5\n");
  ASSERT_EQ(p.splines.size(), 1u);
  const Spline& s = p.splines[0];
  EXPECT_EQ(s.degree, 2);
  ASSERT_EQ(s.points.size(), 5u);
  EXPECT_EQ(s.weights, (std::vector<double>{1, 1, 1, 1, 2}));
  EXPECT_EQ(s.knots, (std::vector<double>{0, 0, 0, 1, 2, 3, 3, 3}));
  const Move& m = only(p, MoveKind::Spline);
  EXPECT_EQ(m.line, 3);
  EXPECT_TRUE(near3(m.to, Vec3(0, 0, 0)));
  EXPECT_TRUE(near3(p.moves.back().to, Vec3(5, 0, 0)));
  EXPECT_EQ(err("F60\nG5.3\n"), "error: p.ngc:2:1: G5.3 without an open G5.2 NURBS");
  EXPECT_EQ(err("F60\nG5.2 X1 Y1 P1 L4\nG5.3\n"),
            "error: p.ngc:3:1: the G5.2 NURBS needs at least L = 4 control points, it has 2");
  EXPECT_EQ(err("F60\nG5.2 X1 Y1 P1\nG1 X5\n"), "error: p.ngc:3:1: the G5.2 NURBS must be closed with G5.3 before G1");
  EXPECT_EQ(err("F60\nG5.2 X1 Y1 P1\nX2 Y2 P1\n"), "error: p.ngc:2:1: G5.2 NURBS is never closed with G5.3");
  EXPECT_EQ(err("F60\nG5.2 X1 Y1\n"), "error: p.ngc:2:1: every G5.2 control point needs a positive weight P");
}

TEST(SplineMath, LengthAndInterpolation) {
  Spline straight;
  straight.degree = 3;
  straight.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)};
  straight.knots = {0, 0, 0, 0, 1, 1, 1, 1};
  EXPECT_NEAR(splineLength(straight), 3.0, 1e-12);
  EXPECT_EQ(checkSpline(straight), "");
  // A quarter circle as a rational quadratic: length pi / 2.
  Spline q;
  q.degree = 2;
  q.points = {Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  q.weights = {1, std::sqrt(0.5), 1};
  q.knots = {0, 0, 0, 1, 1, 1};
  EXPECT_NEAR(splineLength(q), kPi / 2, 1e-9);
  EXPECT_NEAR(splinePoint(q, 0.37).norm(), 1.0, 1e-14);

  std::vector<Vec3> pts;
  for (int i = 0; i < 9; ++i) pts.emplace_back(i, std::sin(i * 0.7), 0.1 * i * i);
  Spline s = interpolateSpline(pts);
  EXPECT_EQ(checkSpline(s), "");
  EXPECT_EQ(s.degree, 3);
  // It passes through every point at its chord-length parameter.
  double total = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) total += (pts[i] - pts[i - 1]).norm();
  double t = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i) t += (pts[i] - pts[i - 1]).norm() / total;
    EXPECT_TRUE(near3(splinePoint(s, i + 1 == pts.size() ? 1.0 : t), pts[i], 1e-9)) << i;
  }
  Spline two = interpolateSpline({Vec3(0, 0, 0), Vec3(2, 2, 0)});
  EXPECT_EQ(two.degree, 1);
  Spline bad = straight;
  bad.knots = {0, 0, 1, 0.5, 1, 1, 1, 1};
  EXPECT_EQ(checkSpline(bad), "the knots decrease at knot 3");
}

}  // namespace
}  // namespace cl::gcode
