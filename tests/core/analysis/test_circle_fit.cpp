// Ballbar figures against circles whose deviations are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/circle_fit.h"

using namespace cl::analysis;

TEST(CircleFit, FitCircleIsExactOnACircle) {
  std::vector<double> x, y;
  for (int k = 0; k < 100; ++k) {
    const double a = 0.3 + 0.05 * k;  // 5 rad of arc, not a full turn
    x.push_back(3 + 7 * std::cos(a));
    y.push_back(-2 + 7 * std::sin(a));
  }
  auto c = fitCircle(x.data(), y.data(), x.size());
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->cx, 3, 1e-9);
  EXPECT_NEAR(c->cy, -2, 1e-9);
  EXPECT_NEAR(c->r, 7, 1e-9);
}

TEST(CircleFit, CollinearPointsHaveNoCircle) {
  std::vector<double> x = {0, 1, 2, 3}, y = {0, 1, 2, 3};
  EXPECT_FALSE(fitCircle(x.data(), y.data(), x.size()).has_value());
}

TEST(CircleFit, OffsetCircleGivesRadialRangeTwiceTheOffset) {
  // Tool on a circle of radius R + d about (e, 0): |P| - R = d + e cos(theta) + O(e^2 / R).
  const double R = 10, d = 0.002, e = 0.003;
  std::vector<double> x, y;
  for (int k = 0; k < 3600; ++k) {
    const double a = 2 * std::numbers::pi * k / 3600;
    x.push_back(e + (R + d) * std::cos(a));
    y.push_back((R + d) * std::sin(a));
  }
  const BallbarData b = ballbar(Circle2{0, 0, R}, x.data(), y.data(), x.size());
  const double second = e * e / (2 * R);  // the neglected term bounds the error
  EXPECT_NEAR(b.fig.radialDevMax, d + e, second);
  EXPECT_NEAR(b.fig.radialDevMin, d - e, second);
  EXPECT_NEAR(b.fig.radialRange, 2 * e, 2 * second);
  EXPECT_NEAR(b.fig.circularDeviation, 0.0, 1e-9);  // exactly a circle about the LSQ centre
  EXPECT_NEAR(b.fig.centreOffset, e, 1e-9);
  EXPECT_NEAR(b.fig.lsq.r, R + d, 1e-9);
  EXPECT_NEAR(b.angleDeg[900], 90.0, 0.02);
}

TEST(CircleFit, NominalCircleFromThePathOrItsShape) {
  const cl::Json circle = {{"type", "circle"}, {"center", {1, 2}}, {"radius", 5}};
  auto c = nominalCircle(circle, {});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->cx, 1);
  EXPECT_EQ(c->cy, 2);
  EXPECT_EQ(c->r, 5);

  std::vector<cl::geo::Vec3> arc, line;
  for (int k = 0; k <= 60; ++k) {
    const double a = k * std::numbers::pi / 60;  // half a turn
    arc.emplace_back(4 + 3 * std::cos(a), 3 * std::sin(a), 0);
    line.emplace_back(k, 2.0 * k, 0);
  }
  auto fitted = nominalCircle(cl::Json{{"type", "nurbs"}}, arc);
  ASSERT_TRUE(fitted.has_value());
  EXPECT_NEAR(fitted->cx, 4, 1e-9);
  EXPECT_NEAR(fitted->r, 3, 1e-9);
  EXPECT_FALSE(nominalCircle(cl::Json{{"type", "polyline"}}, line).has_value());
}
