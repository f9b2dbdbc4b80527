// The NURBS circle is an exact conic: same contour error and length as the
// analytic circle. Also knot handling of B-splines.
#include <gtest/gtest.h>

#include <cmath>

#include "geo_test_util.h"

namespace cl::geo {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(NurbsCircle, SameDistanceAsTheAnalyticCircle) {
  Vec3 c(3, -2, 0);
  double r = 7;
  auto nurbs = test::nurbsCircle(c, r);
  ArcSpec s;
  s.center = c;
  s.radius = r;
  s.sweep = 2 * kPi;
  auto arc = makeArc(s);
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> U(-1, 1);
  int n = 0;
  for (double scale : {1e-9, 1e-3, 0.5, 3.0, 7.0, 9.0, 30.0, 1e4}) {
    for (int i = 0; i < 250; ++i) {
      Vec3 q = c + scale * Vec3(U(rng), U(rng), i % 3 == 0 ? U(rng) : 0.0);
      double dn = nurbs->nearest(q).distance, da = arc->nearest(q).distance;
      EXPECT_NEAR(dn, da, 1e-9) << "q = " << q.transpose();
      ++n;
    }
  }
  EXPECT_EQ(n, 2000);
  EXPECT_NEAR(nurbs->nearest(c).distance, r, 1e-12);
}

TEST(NurbsCircle, LengthIsTwoPiR) {
  auto nurbs = test::nurbsCircle({0, 0, 0}, 7);
  EXPECT_NEAR(nurbs->length(), 2 * kPi * 7, 1e-9 * 2 * kPi * 7);
  EXPECT_NEAR(nurbs->lengthAt(0.25), 0.5 * kPi * 7, 1e-12 * 7);  // a quarter per knot span
  EXPECT_TRUE(nurbs->closed());
  EXPECT_NEAR(nurbs->curvature(0.1), 1 / 7.0, 1e-12);
  EXPECT_NEAR(nurbs->curvature(0.6), 1 / 7.0, 1e-12);
}

TEST(BSpline, DefaultKnotsAreClampedUniform) {
  std::vector<Vec3> p = {{0, 0, 0}, {1, 2, 0}, {3, 3, 0}, {5, 1, 0}, {6, -1, 0}};
  auto a = makeBSpline(3, p);
  auto b = makeBSpline(3, p, {0, 0, 0, 0, 0.5, 1, 1, 1, 1});
  EXPECT_EQ(a->u0(), 0.0);
  EXPECT_EQ(a->u1(), 1.0);
  EXPECT_EQ(a->start(), p.front());  // clamped: interpolates the end points
  EXPECT_NEAR((a->end() - p.back()).norm(), 0.0, 1e-15);
  for (double u : {0.1, 0.37, 0.5, 0.81}) EXPECT_NEAR((a->point(u) - b->point(u)).norm(), 0.0, 1e-14);
}

TEST(BSpline, DegreeOneIsThePolyline) {
  std::vector<Vec3> p = {{0, 0, 0}, {2, 1, 0}, {3, 4, 0}};
  auto b = makeBSpline(1, p);
  EXPECT_NEAR((b->point(0.5) - p[1]).norm(), 0.0, 1e-15);
  EXPECT_NEAR(b->length(), std::sqrt(5.0) + std::sqrt(10.0), 1e-12);
  ASSERT_EQ(b->corners().size(), 1u);
  EXPECT_EQ(b->corners()[0], 0.5);
}

TEST(BSpline, UniformUnclampedUsesTheInnerDomain) {
  std::vector<Vec3> p = {{0, 0, 0}, {1, 2, 0}, {3, 3, 0}, {5, 1, 0}};
  auto b = makeBSpline(2, p, {0, 1, 2, 3, 4, 5, 6});
  EXPECT_EQ(b->u0(), 2.0);
  EXPECT_EQ(b->u1(), 4.0);
  // Uniform quadratic: the curve starts at the midpoint of the first two points.
  EXPECT_NEAR((b->start() - 0.5 * (p[0] + p[1])).norm(), 0.0, 1e-15);
}

TEST(Nurbs, EqualWeightsGiveTheBSpline) {
  std::vector<Vec3> p = {{0, 0, 0}, {1, 2, 1}, {3, 3, 0}, {5, 1, 2}, {6, -1, 0}};
  auto a = makeBSpline(3, p);
  auto b = makeNurbs(3, p, {2, 2, 2, 2, 2}, {});
  for (double u : {0.0, 0.2, 0.5, 0.9, 1.0}) EXPECT_NEAR((a->point(u) - b->point(u)).norm(), 0.0, 1e-14);
}

}  // namespace
}  // namespace cl::geo
