// Arc length, its inverse, derivatives and curvature of every curve type.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/arc_length.h"

#include "geo_test_util.h"

namespace cl::geo {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(TestReference, KronrodIntegratesKnownFunctions) {
  EXPECT_NEAR(test::adaptiveIntegral([](double x) { return std::sin(x); }, 0, kPi, 1e-14), 2.0, 1e-13);
  EXPECT_NEAR(test::adaptiveIntegral([](double x) { return std::sqrt(x); }, 0, 1, 1e-14), 2.0 / 3.0, 1e-12);
}

class PerType : public ::testing::TestWithParam<test::NamedCurve> {};

TEST_P(PerType, LengthMatchesAdaptiveQuadrature) {
  const Curve& c = *GetParam().curve;
  double ref = test::referenceLength(c, c.u1());
  EXPECT_NEAR(c.length(), ref, 1e-12 * ref) << GetParam().name;
  for (int i = 1; i < 10; ++i) {
    double u = c.u0() + (c.u1() - c.u0()) * (i / 10.0 + 0.013);
    double r = test::referenceLength(c, u);
    EXPECT_NEAR(c.lengthAt(u), r, 1e-12 * ref) << GetParam().name << " u=" << u;
  }
}

TEST_P(PerType, ParamAtInvertsLengthAt) {
  const Curve& c = *GetParam().curve;
  double span = c.u1() - c.u0();
  EXPECT_EQ(c.paramAt(0.0), c.u0());
  EXPECT_EQ(c.paramAt(c.length()), c.u1());
  EXPECT_EQ(c.paramAt(-1.0), c.u0());
  EXPECT_EQ(c.paramAt(c.length() + 1.0), c.u1());
  for (int i = 0; i <= 50; ++i) {
    double u = c.u0() + span * (i / 50.0) * 0.9973;
    EXPECT_NEAR(c.paramAt(c.lengthAt(u)), u, 1e-10 * span) << GetParam().name << " u=" << u;
    double s = c.length() * i / 50.0;
    EXPECT_NEAR(c.lengthAt(c.paramAt(s)), s, 1e-10 * c.length()) << GetParam().name << " s=" << s;
  }
}

TEST_P(PerType, DerivativesMatchFiniteDifferences) {
  const Curve& c = *GetParam().curve;
  double span = c.u1() - c.u0(), h = 1e-5 * span;
  std::vector<double> corners = c.corners();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.01, 0.99);
  for (int i = 0; i < 40; ++i) {
    double u = c.u0() + span * U(rng);
    bool nearCorner = false;
    for (double k : corners) nearCorner = nearCorner || std::fabs(u - k) < 3 * h;
    if (nearCorner) continue;
    Vec3 p, d1, d2, pa, da, dda, pb, db, ddb;
    c.eval(u, p, d1, d2);
    c.eval(u - h, pa, da, dda);
    c.eval(u + h, pb, db, ddb);
    EXPECT_NEAR((p - c.point(u)).norm(), 0.0, 1e-12 * (1 + p.norm()));
    Vec3 fd1 = (pb - pa) / (2 * h), fd2 = (db - da) / (2 * h);
    double s1 = std::max(1.0, d1.norm()), s2 = std::max(1.0, d2.norm());
    EXPECT_NEAR((fd1 - d1).norm() / s1, 0.0, 1e-6) << GetParam().name << " u=" << u;
    EXPECT_NEAR((fd2 - d2).norm() / s2, 0.0, 1e-5) << GetParam().name << " u=" << u;
  }
}

TEST_P(PerType, PolylineStaysWithinTolerance) {
  const Curve& c = *GetParam().curve;
  double tol = 0.01;
  std::vector<Vec3> pts = c.polyline(tol);
  ASSERT_GE(pts.size(), 2u);
  EXPECT_NEAR((pts.front() - c.start()).norm(), 0.0, 1e-9);
  EXPECT_NEAR((pts.back() - c.end()).norm(), 0.0, 1e-9);
  // Every polyline vertex is on the curve.
  for (std::size_t i = 0; i < pts.size(); i += 1 + pts.size() / 50)
    EXPECT_LT(c.nearest(pts[i]).distance, 1e-9) << GetParam().name;
}

TEST_P(PerType, BoundsContainTheCurve) {
  const Curve& c = *GetParam().curve;
  Vec3 lo, hi;
  ASSERT_TRUE(c.bounds(lo, hi)) << GetParam().name;
  for (int i = 0; i <= 2000; ++i) {
    Vec3 p = c.point(c.u0() + (c.u1() - c.u0()) * i / 2000.0);
    EXPECT_TRUE((p.array() >= lo.array() - 1e-12).all() && (p.array() <= hi.array() + 1e-12).all())
        << GetParam().name << " i=" << i;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryType, PerType, ::testing::ValuesIn(test::curveZoo()),
                         [](const auto& p) { return p.param.name; });

TEST(Curvature, CircleIsOneOverRadiusWithTheTurnSign) {
  ArcSpec s;
  s.radius = 2.5;
  s.sweep = 3.0;
  auto ccw = makeArc(s);
  s.sweep = -3.0;
  auto cw = makeArc(s);
  for (double u : {0.0, 0.7, 2.9}) {
    EXPECT_NEAR(ccw->curvature(u), 0.4, 1e-14);
    EXPECT_NEAR(ccw->signedCurvatureXY(u), 0.4, 1e-14);
    EXPECT_NEAR(cw->signedCurvatureXY(u), -0.4, 1e-14);
  }
}

TEST(Curvature, HelixIsROverRSquaredPlusCSquared) {
  ArcSpec s;
  s.radius = 3;
  s.sweep = 2 * kPi * 4;
  s.rise = 4 * 2.0;  // pitch 2 mm: c = pitch / (2 pi)
  auto h = makeArc(s);
  double c = 2.0 / (2 * kPi);
  EXPECT_NEAR(h->curvature(1.3), 3 / (9 + c * c), 1e-14);
  EXPECT_NEAR(h->length(), 4 * std::sqrt(std::pow(2 * kPi * 3, 2) + 4.0), 1e-12);
}

TEST(Curvature, ParabolaAtItsVertexIsTwoA) {
  auto p = makeParabola(1.0 / 15.0, 15, -15, 0, 30);
  EXPECT_NEAR(p->curvature(15.0), 2.0 / 15.0, 1e-15);
  EXPECT_NEAR(p->signedCurvatureXY(15.0), 2.0 / 15.0, 1e-15);  // turning left along +x
  auto back = makeParabola(1.0 / 15.0, 15, -15, 30, 0);  // travelled towards -x: u = -x
  EXPECT_NEAR(back->signedCurvatureXY(-15.0), -2.0 / 15.0, 1e-15);
  EXPECT_EQ(back->u0(), -30.0);
  EXPECT_EQ(back->start(), Vec3(30, 0, 0));
}

TEST(Curvature, InvoluteIsOneOverRT) {
  auto c = makeInvolute({0, 0, 0}, 4, 0.5, 12.0);
  for (double t : {0.5, 1.0, 3.0, 11.0}) EXPECT_NEAR(c->curvature(t), 1 / (4 * t), 1e-13 / t);
  // s = r t^2 / 2, exact.
  EXPECT_NEAR(c->length(), 4 * (144.0 - 0.25) / 2, 1e-12);
  EXPECT_NEAR(c->lengthAt(3.0), 4 * (9.0 - 0.25) / 2, 1e-12);
}

TEST(Tangent, InvoluteStartOnTheBaseCircleUsesTheLimit) {
  auto c = makeInvolute({0, 0, 0}, 4, 0.0, 2.0);  // p'(0) = 0
  Vec3 t = c->tangent(0.0);
  EXPECT_NEAR((t - Vec3(1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(c->curvature(0.0), 0.0);  // undefined at a stationary point: 0 by convention
}

TEST(Dim, IsTwoOnlyWhenEveryPointHasZeroZ) {
  EXPECT_EQ(makeLine({0, 0, 0}, {1, 1, 0})->dim(), 2);
  EXPECT_EQ(makeLine({0, 0, 0}, {1, 1, 1e-9})->dim(), 3);
  EXPECT_EQ(makeBezier({{0, 0, 0}, {1, 2, 0}, {3, 0, 0}})->dim(), 2);
  EXPECT_EQ(makeBezier({{0, 0, 0}, {1, 2, 0.5}, {3, 0, 0}})->dim(), 3);
  ArcSpec s;
  s.sweep = 1;
  EXPECT_EQ(makeArc(s)->dim(), 2);
  s.rise = 1;
  EXPECT_EQ(makeArc(s)->dim(), 3);
}

}  // namespace
}  // namespace cl::geo

// Issue 15 item 5: a million-piece spline on [0, 1] refined every piece to its
// noise-floor depth, because its speed at a quadrature node is only known to
// ~eps |u| / h relative (the node's u is rounded, then scaled by 1/h into the piece).
// The table must stop at that floor: a few cuts per piece, and still the exact total.
namespace cl::geo {
namespace {

TEST(ArcLengthTableNoise, ShortPiecesFarFromZeroStopAtTheParameterResolution) {
  const std::size_t n = 200000;
  const double h = 1.0 / static_cast<double>(n);
  std::vector<double> breaks(n + 1);
  for (std::size_t k = 0; k <= n; ++k) breaks[k] = static_cast<double>(k) * h;
  breaks[n] = 1.0;
  // speed(u) = f(t) / h with t the position inside piece k, as SplineCurve computes it.
  std::size_t k = 0;
  auto speed = [&](double u) {
    while (k + 1 < n && u > breaks[k + 1]) ++k;
    while (k > 0 && u < breaks[k]) --k;
    const double hk = breaks[k + 1] - breaks[k];
    const double t = (u - breaks[k]) / hk;
    return (1.0 + 0.3 * t * t + 0.05 * std::sin(3.0 * t)) / hk;
  };
  detail::ArcLengthTable table;
  table.build(speed, breaks);
  // Each piece integrates to 1 + 0.1 + 0.05 (1 - cos 3) / 3 exactly.
  const double perPiece = 1.1 + 0.05 * (1.0 - std::cos(3.0)) / 3.0;
  EXPECT_NEAR(table.total(), perPiece * static_cast<double>(n), 1e-9 * perPiece * static_cast<double>(n));
  // Two cuts per piece (the settled halves) plus some slack, not the 64 per piece
  // of the refinement budget that the noise used to exhaust.
  EXPECT_LE(table.memoryBytes(), 2 * sizeof(double) * 4 * (n + 1));
}

}  // namespace
}  // namespace cl::geo
