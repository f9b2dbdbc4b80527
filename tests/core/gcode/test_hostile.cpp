// Hostile input (issue 15): lines, nesting and loops that used to crash, hang or
// run super-linearly. Each test here failed (crash, or minutes of run time under
// ctest's timeout for this file) before its fix.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gcode/csv_reader.h"
#include "gcode/path_build.h"
#include "gcode_test_util.h"

namespace cl::gcode {
namespace {

using testing::err;
using testing::run;

// `#1=` and 30,000 '#': the indirect parameters recursed without a bound and
// overflowed the stack. Now the line is refused for its length (LinuxCNC's 256),
// and within the length the recursion has a depth limit.
TEST(Hostile, ThirtyThousandHashesAreALocatedError) {
  EXPECT_EQ(err("G21\n#1=" + std::string(30000, '#') + "1\n"),
            "error: p.ngc:2:257: the line is 30004 characters long; at most 256 are allowed (LinuxCNC's limit)");
  EXPECT_EQ(err("#1=" + std::string(200, '#') + "1\n"), "error: p.ngc:1:37: expression nested too deeply");
  EXPECT_EQ(err("#1=" + std::string(100, '[') + "1" + std::string(100, ']') + "\n"),
            "error: p.ngc:1:37: expression nested too deeply");
  // A line of exactly 256 characters is read.
  std::string line = "G0 X1 (" + std::string(256 - 8, 'c') + ")";
  ASSERT_EQ(line.size(), 256u);
  EXPECT_EQ(run(line + "\n").moves.size(), 1u);
}

std::string nestedIfs(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += "o" + std::to_string(i) + " if [1]\n";
  s += "G1 X1 F60\n";
  for (int i = n - 1; i >= 0; --i) s += "o" + std::to_string(i) + " endif\n";
  return s;
}

// 100,000 nested 'o if' blocks took 20 s (each endif searched back through every
// line before it): 200,000 took over a minute (the time limit of this test). The
// index is built in one pass.
TEST(Hostile, DeeplyNestedStructuresAreIndexedInLinearTime) {
  Program p = run(nestedIfs(200000));
  ASSERT_EQ(p.moves.size(), 1u);
  // Nested loops with a break at the bottom, and else-chains, at the same depth.
  std::string s;
  const int n = 30000;
  for (int i = 0; i < n; ++i) s += "o" + std::to_string(i) + " while [1]\n";
  s += "G1 X2 F60\n";
  for (int i = n - 1; i >= 0; --i) s += "o" + std::to_string(i) + " break\no" + std::to_string(i) + " endwhile\n";
  for (int i = 0; i < n; ++i) s += "o<e" + std::to_string(i) + "> if [0]\no<e" + std::to_string(i) + "> else\n";
  s += "G1 X3\n";
  for (int i = n - 1; i >= 0; --i) s += "o<e" + std::to_string(i) + "> endif\n";
  p = run(s);
  ASSERT_EQ(p.moves.size(), 2u);
  EXPECT_DOUBLE_EQ(p.moves[1].to.x(), 3.0);
}

// An end point at 1e300 (a value of an expression) is refused where it is written.
TEST(Hostile, CoordinatesBeyondReachAreLocated) {
  EXPECT_EQ(err("G0 X0\nG1 F60 Y[10 ** 300]\n"),
            "error: p.ngc:2:8: Y = 1e+300 mm (machine) is beyond the reach of a path: coordinates are "
            "limited to +-1e+09 mm");
}

// Length of the quadratic Bezier P0 P1 P2 in closed form (long double):
// |B'(t)| = 2 sqrt(c t^2 + d t + e) with a = P1 - P0, b = P2 - 2 P1 + P0,
// c = |b|^2, d = 2 a.b, e = |a|^2.
double quadraticLength(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  using L = long double;
  L ax = static_cast<L>(p1.x()) - p0.x(), ay = static_cast<L>(p1.y()) - p0.y();
  L bx = static_cast<L>(p2.x()) - 2 * static_cast<L>(p1.x()) + p0.x();
  L by = static_cast<L>(p2.y()) - 2 * static_cast<L>(p1.y()) + p0.y();
  L c = bx * bx + by * by, d = 2 * (ax * bx + ay * by), e = ax * ax + ay * ay;
  auto F = [&](L t) {
    L S = std::sqrt(c * t * t + d * t + e), sc = std::sqrt(c);
    return (2 * c * t + d) * S / (4 * c) + (4 * c * e - d * d) / (8 * c * sc) * std::log(2 * sc * S + 2 * c * t + d);
  };
  return static_cast<double>(2 * (F(1) - F(0)));
}

// G5.1 from (10, 0) with its control point 0.02 mm away: the speed of the piece
// carries rounding noise of ~1e-13 relative, and the arc-length table halved every
// interval to depth 30 trying to beat it (hours, past 1.6 GB). Now it stops at the
// noise floor, and the length is right to that level.
TEST(Hostile, NearCuspQuadraticSplineBuildsItsPath) {
  Program p = run("G1 X10 F100\nG5.1 X1 Y0.01 I0.02 J-0.02\nM2\n");
  ASSERT_EQ(p.moves.size(), 2u);
  auto path = buildPath(p, {});
  double exact = 10.0 + quadraticLength(Vec3(10, 0, 0), Vec3(10.02, -0.02, 0), Vec3(1, 0.01, 0));
  EXPECT_NEAR(path->length(), exact, 1e-10 * exact);
  EXPECT_NEAR(path->paramAt(path->lengthAt(1.5)), 1.5, 1e-9);
}

// One x of 12.01e-308 in a CSV spline hung ArcLengthTable::refine the same way.
// Any curve through the points in order is at least as long as their polyline.
TEST(Hostile, CsvSplineWithATinyCoordinateBuilds) {
  CsvOptions o;
  o.spline = true;
  Program p = readCsvText("0,0\n12.01e-308,1\n2,0\n3,1\n4,0\n", "t.csv", o);
  BuildOptions bo;
  bo.programFeed = false;
  auto path = buildPath(p, bo);
  double chords = 1.0 + std::sqrt(5.0) + 2 * std::sqrt(2.0);
  EXPECT_TRUE(std::isfinite(path->length()));
  EXPECT_GE(path->length(), chords - 1e-12);
  EXPECT_LE(path->length(), 2 * chords);
}

}  // namespace
}  // namespace cl::gcode
