// The exact nearest point of every curve type against a dense brute force.
#include <gtest/gtest.h>

#include <cmath>

#include "geo_test_util.h"

namespace cl::geo {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expectConsistent(const Curve& c, const Vec3& q, const Nearest& n) {
  EXPECT_GE(n.distance, 0.0);
  EXPECT_GE(n.u, c.u0());
  EXPECT_LE(n.u, c.u1());
  EXPECT_NEAR((c.point(n.u) - n.point).norm(), 0.0, 1e-9);
  EXPECT_NEAR((n.point - q).norm(), n.distance, 1e-12 * (1 + n.distance));
}

void expectMatchesBrute(const Curve& c, const test::BruteForce& brute, const Vec3& q, const std::string& what) {
  Nearest n = c.nearest(q);
  Nearest b = brute(q);
  SCOPED_TRACE(what + " q=(" + std::to_string(q.x()) + ", " + std::to_string(q.y()) + ", " +
               std::to_string(q.z()) + ")");
  EXPECT_NEAR(n.distance, b.distance, 1e-9);
  expectConsistent(c, q, n);
}

class NearestVsBrute : public ::testing::TestWithParam<test::NamedCurve> {};

TEST_P(NearestVsBrute, AgreesOnRandomPointsNearAndFar) {
  const Curve& c = *GetParam().curve;
  std::mt19937 rng(12345);
  test::BruteForce brute(c);
  for (double nearMm : {0.05, 2.0})
    for (const Vec3& q : test::queryPoints(c, rng, 60, 20, nearMm)) expectMatchesBrute(c, brute, q, GetParam().name);
}

TEST_P(NearestVsBrute, PointsOnTheCurveHaveDistanceZero) {
  const Curve& c = *GetParam().curve;
  for (int i = 0; i <= 20; ++i) {
    double u = c.u0() + (c.u1() - c.u0()) * i / 20.0;
    Vec3 q = c.point(u);
    Nearest n = c.nearest(q);
    EXPECT_NEAR(n.distance, 0.0, 1e-9) << GetParam().name << " u=" << u;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryType, NearestVsBrute, ::testing::ValuesIn(test::curveZoo()),
                         [](const auto& p) { return p.param.name; });

TEST(NearestHardCases, CentreOfACircleIsAtRadiusFromEveryPoint) {
  ArcSpec s;
  s.center = {3, -2, 0};
  s.radius = 7;
  s.sweep = 2 * kPi;
  auto c = makeArc(s);
  Nearest n = c->nearest(s.center);
  EXPECT_NEAR(n.distance, 7.0, 1e-12);
  // Above the centre: every point at sqrt(R^2 + h^2).
  EXPECT_NEAR(c->nearest(s.center + Vec3(0, 0, 2)).distance, std::sqrt(53.0), 1e-12);
  auto nc = test::nurbsCircle(s.center, 7);
  EXPECT_NEAR(nc->nearest(s.center).distance, 7.0, 1e-12);
}

TEST(NearestHardCases, PartialArcCentreAndOutsideSweepGoToTheEnds) {
  ArcSpec s;
  s.radius = 2;
  s.start = 0;
  s.sweep = kPi / 2;  // first quadrant
  auto c = makeArc(s);
  Nearest n = c->nearest(Vec3(-3, -0.01, 0));  // behind the arc: nearest is an end
  Nearest b = test::bruteNearest(*c, Vec3(-3, -0.01, 0));
  EXPECT_NEAR(n.distance, b.distance, 1e-12);
  EXPECT_NEAR(c->nearest(Vec3::Zero()).distance, 2.0, 1e-15);
}

TEST(NearestHardCases, ClosedBezierNearItsStartAndEnd) {
  auto c = makeBezier({{0, 0, 0}, {50, -200, 0}, {150, 200, 0}, {0, 0, 0}});
  test::BruteForce brute(*c);
  for (const Vec3& q : {Vec3(0, 0, 0), Vec3(0.3, -0.2, 0), Vec3(-1, 0.5, 0), Vec3(2, 1, 0), Vec3(0.01, 0.02, 0)}) {
    expectMatchesBrute(*c, brute, q, "closed bezier");
  }
  EXPECT_EQ(c->nearest(Vec3::Zero()).distance, 0.0);
}

TEST(NearestHardCases, HelixWithManyTurnsFindsTheRightTurn) {
  ArcSpec s;
  s.radius = 10;
  s.sweep = 2 * kPi * 50;
  s.rise = 50 * 0.5;
  auto c = makeArc(s);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  test::BruteForce brute(*c);
  for (int i = 0; i < 20; ++i) {
    double u = c->u1() * U(rng);
    Vec3 q = c->point(u) + Vec3(0.2 * U(rng) - 0.1, 0.2 * U(rng) - 0.1, 0.4 * U(rng) - 0.2);
    Nearest n = c->nearest(q);
    EXPECT_NEAR(n.distance, brute(q).distance, 1e-9);
  }
  // On the axis every point of a turn is equally far in the plane: the height decides.
  Nearest axis = c->nearest(Vec3(0, 0, 12.3));
  EXPECT_NEAR(axis.distance, 10.0, 1e-12);
  // Between two turns, halfway up: the turns below and above are equally far,
  // a little under half the pitch because the helix is slanted.
  Vec3 between = c->point(2 * kPi * 17) + Vec3(0, 0, 0.25);
  Nearest nb = c->nearest(between);
  EXPECT_NEAR(nb.distance, brute(between).distance, 1e-9);
  EXPECT_NEAR(nb.distance, 0.25 * std::cos(std::atan(0.5 / (2 * kPi * 10))), 1e-7);
}

TEST(NearestHardCases, InvoluteSpiralBetweenArmsAndOnTheBaseCircle) {
  auto c = makeInvolute(Vec3::Zero(), 3, 0, 8 * kPi);
  test::BruteForce brute(*c);
  // q on the base circle is the centre of curvature of some point of the curve.
  for (double a : {0.0, 1.0, 2.5, 4.0}) {
    Vec3 q(3 * std::cos(a), 3 * std::sin(a), 0);
    expectMatchesBrute(*c, brute, q, "base circle");
  }
  // Radially between consecutive arms (arms are 2 pi r = 18.85 mm apart).
  for (double rad : {20.0, 30.0, 45.0, 60.0}) expectMatchesBrute(*c, brute, Vec3(rad, 0.3 * rad, 0), "between arms");
  // The distance along a normal is |L - r t| (see involute.cpp): a point on the
  // normal at t = 10, 1.5 mm outwards.
  double t = 10;
  Vec3 p = c->point(t), normal(std::sin(t), -std::cos(t), 0);
  Nearest n = c->nearest(p + 1.5 * normal);
  EXPECT_NEAR(n.distance, 1.5, 1e-12);
  EXPECT_NEAR(n.u, t, 1e-9);
}

TEST(NearestHardCases, CentresOfCurvatureOfParabolaAndBezier) {
  // At the centre of curvature of the vertex the distance is flat to fourth order.
  auto par = makeParabola(0.5, 1, 2, -4, 5);
  Vec3 centre(1, 2 + 1 / (2 * 0.5), 0);
  Nearest n = par->nearest(centre);
  EXPECT_NEAR(n.distance, 1.0, 1e-12);  // the vertex, at the radius of curvature 1 / (2a)
  EXPECT_NEAR(n.u, 1.0, 1e-5);
  test::BruteForce bp(*par);
  EXPECT_NEAR(n.distance, bp(centre).distance, 1e-9);
  auto bez = makeBezier({{0, 0, 0}, {2, 4, 0}, {6, 4, 1}, {9, -1, 0}});
  test::BruteForce bb(*bez);
  for (double u : {0.2, 0.5, 0.8}) {
    Vec3 p, d1, d2;
    bez->eval(u, p, d1, d2);
    // Centre of curvature: p + N / kappa with N the principal normal.
    Vec3 t = d1.normalized(), nrm = (d2 - d2.dot(t) * t).normalized();
    Vec3 q = p + nrm / bez->curvature(u);
    expectMatchesBrute(*bez, bb, q, "bezier centre of curvature");
  }
}

TEST(NearestHardCases, PolylineCornersAreNearest) {
  auto c = makePolyline({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}});
  // Outside the corner, on its bisector: the corner itself.
  Nearest n = c->nearest(Vec3(13, -4, 0));
  EXPECT_EQ(n.u, 1.0);
  EXPECT_EQ(n.point, Vec3(10, 0, 0));
  EXPECT_DOUBLE_EQ(n.distance, 5.0);
  // Inside the corner: the nearer leg.
  EXPECT_NEAR(c->nearest(Vec3(9, 3, 0)).distance, 1.0, 1e-15);
}

TEST(NearestHardCases, CompositeJointIsNearest) {
  std::vector<std::unique_ptr<Curve>> parts;
  parts.push_back(makeLine({0, 0, 0}, {10, 0, 0}));
  parts.push_back(makeLine({10, 0, 0}, {10, 10, 0}));
  auto c = makeComposite(std::move(parts));
  Nearest n = c->nearest(Vec3(12, -2, 0));
  EXPECT_EQ(n.u, 1.0);
  EXPECT_NEAR(n.distance, std::sqrt(8.0), 1e-15);
}

TEST(NearestHardCases, NonFiniteQueryGivesNaNNotAHang) {
  for (const auto& nc : test::curveZoo()) {
    Nearest n = nc.curve->nearest(Vec3(std::nan(""), 0, 0));
    EXPECT_TRUE(std::isnan(n.distance)) << nc.name;
  }
}

}  // namespace
}  // namespace cl::geo
