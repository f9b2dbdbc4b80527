// Composites and polylines (parameter mapping, corners, segment info, gaps,
// large programs), arc boxes, nearestWithin, clones and factory errors.
#include <gtest/gtest.h>

#include <cmath>

#include "geo_test_util.h"

namespace cl::geo {
namespace {

constexpr double kPi = 3.14159265358979323846;

ArcSpec arcSpec(const Vec3& c, double r, double start, double sweep) {
  ArcSpec s;
  s.center = c;
  s.radius = r;
  s.start = start;
  s.sweep = sweep;
  return s;
}

TEST(Composite, MapsEachPieceOntoOneUnitOfU) {
  std::vector<std::unique_ptr<Curve>> parts;
  parts.push_back(makeLine({0, 0, 0}, {10, 0, 0}));
  parts.push_back(makeArc(arcSpec({10, 5, 0}, 5, -kPi / 2, kPi)));  // tangent continuation, u in [0, pi]
  parts.push_back(makeLine({10, 10, 0}, {10, 20, 0}));              // corner: turns by 90 deg
  std::vector<SegmentInfo> info(3);
  info[1].kind = SegmentInfo::Kind::Feed;
  info[1].feed_mm_s = 25;
  info[1].sourceLine = 7;
  info[2].kind = SegmentInfo::Kind::Rapid;
  auto c = makeComposite(std::move(parts), info);
  EXPECT_EQ(c->u0(), 0.0);
  EXPECT_EQ(c->u1(), 3.0);
  EXPECT_NEAR((c->point(1.5) - Vec3(15, 5, 0)).norm(), 0, 1e-14);  // the arc's middle
  EXPECT_NEAR(c->length(), 10 + 5 * kPi + 10, 1e-12);
  EXPECT_NEAR(c->lengthAt(1.5), 10 + 2.5 * kPi, 1e-12);
  EXPECT_NEAR(c->paramAt(10 + 2.5 * kPi), 1.5, 1e-14);
  // d/du scales by the piece's own domain length (pi for the arc).
  Vec3 p, d1, d2;
  c->eval(1.5, p, d1, d2);
  EXPECT_NEAR(d1.norm(), 5 * kPi, 1e-12);
  EXPECT_NEAR(c->curvature(1.5), 0.2, 1e-13);
  // Only the real corner is listed, not the tangent joint at u = 1.
  EXPECT_EQ(c->corners(), std::vector<double>{2.0});
  const std::vector<SegmentInfo>* seg = c->segments();
  ASSERT_TRUE(seg != nullptr && seg->size() == 3);
  std::vector<SegmentInfo> got = *seg;
  EXPECT_EQ(got.at(1).sourceLine, 7);
  EXPECT_EQ(got.at(1).feed_mm_s, 25.0);
  EXPECT_EQ(got.at(2).kind, SegmentInfo::Kind::Rapid);
  EXPECT_EQ(makeComposite([] {
              std::vector<std::unique_ptr<Curve>> v;
              v.push_back(makeLine({0, 0, 0}, {1, 0, 0}));
              return v;
            }())
                ->segments(),
            nullptr);
}

TEST(Composite, NestedPiecesAndTheirCornersMapThrough) {
  std::vector<std::unique_ptr<Curve>> inner;
  inner.push_back(makePolyline({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}));  // corner at its u = 1 of [0, 2]
  std::vector<std::unique_ptr<Curve>> outer;
  outer.push_back(makeLine({-1, 0, 0}, {0, 0, 0}));
  outer.push_back(makeComposite(std::move(inner)));
  auto c = makeComposite(std::move(outer));
  EXPECT_EQ(c->corners(), std::vector<double>{1.5});
  EXPECT_NEAR(c->nearest(Vec3(2, -1, 0)).distance, std::sqrt(2.0), 1e-15);
  EXPECT_EQ(c->nearest(Vec3(2, -1, 0)).u, 1.5);
}

TEST(Composite, GapsAreNamedWithTheirSize) {
  std::vector<std::unique_ptr<Curve>> parts;
  parts.push_back(makeLine({0, 0, 0}, {1, 0, 0}));
  parts.push_back(makeLine({1, 0, 0}, {2, 0, 0}));
  parts.push_back(makeLine({2, 0.25, 0}, {3, 0, 0}));
  try {
    makeComposite(std::move(parts));
    FAIL() << "gap accepted";
  } catch (const GeometryError& e) {
    EXPECT_STREQ(e.what(), "segments[2] starts 0.25 mm away from the end of segments[1] (allowed gap 1e-06 mm)");
    EXPECT_EQ(e.key(), "segments");
    EXPECT_EQ(e.index(), 2);
  }
  std::vector<std::unique_ptr<Curve>> ok;
  ok.push_back(makeLine({0, 0, 0}, {1, 0, 0}));
  ok.push_back(makeLine({1, 0, 5e-7}, {2, 0, 0}));  // within the default tolerance
  EXPECT_NO_THROW(makeComposite(std::move(ok)));
  EXPECT_THROW(makeComposite({}), GeometryError);
}

// A program like the ones CAM writes: rows of short G1 lines and G2/G3 arcs.
std::unique_ptr<Curve> program(int rows, int perRow) {
  std::vector<std::unique_ptr<Curve>> parts;
  Vec3 a(0, 0, 0);
  double dir = 1;
  for (int r = 0; r < rows; ++r) {
    for (int i = 0; i < perRow; ++i) {
      Vec3 b = a + Vec3(dir * 0.5, 0, 0);
      if (i % 2) {
        double sw = (i % 4 == 1 ? 1 : -1) * 0.6, rr = 0.25 / std::sin(0.3);
        Vec3 left = dir * Vec3(0, 1, 0);
        Vec3 c = 0.5 * (a + b) + (sw > 0 ? 1 : -1) * rr * std::cos(0.3) * left;
        parts.push_back(makeArc(arcSpec(c, rr, std::atan2(a.y() - c.y(), a.x() - c.x()), sw)));
      } else {
        parts.push_back(makeLine(a, b));
      }
      a = b;
    }
    parts.push_back(makeArc(arcSpec(a + Vec3(0, 1, 0), 1, -kPi / 2, dir * kPi)));
    a += Vec3(0, 2, 0);
    dir = -dir;
  }
  return makeComposite(std::move(parts));
}

TEST(Composite, LargeProgramNearestAndTrackingAreExact) {
  auto c = program(40, 500);  // 20,040 moves, rows 2 mm apart
  test::BruteForce brute(*c, 0.01);
  std::mt19937 rng(11);
  for (const Vec3& q : test::queryPoints(*c, rng, 60, 20, 0.8)) {
    Nearest n = c->nearest(q);
    EXPECT_NEAR(n.distance, brute(q).distance, 1e-9);
    EXPECT_NEAR((c->point(n.u) - n.point).norm(), 0, 1e-9);
  }
  NearestTracker t(*c);
  std::normal_distribution<double> N(0, 0.01);
  for (double s = 0; s < c->length(); s += 0.37) {
    Vec3 q = c->point(c->paramAt(std::max(0.0, s - 0.1))) + Vec3(N(rng), N(rng), 0);
    ASSERT_EQ(t(q).distance, c->nearest(q).distance) << "s = " << s;
  }
}

TEST(Polyline, CornersAreOnlyRealDirectionChanges) {
  auto c = makePolyline({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {3, 2, 0}});
  EXPECT_EQ(c->corners(), (std::vector<double>{2.0, 3.0}));
  EXPECT_EQ(c->u1(), 4.0);
  EXPECT_EQ(c->point(2.5), Vec3(2, 0.5, 0));
  EXPECT_NEAR(c->paramAt(2.5), 2.5, 1e-15);
  EXPECT_EQ(c->polyline(0.1).size(), 5u);
}

TEST(Polyline, HundredThousandPointsTrackExactly) {
  std::vector<Vec3> p;
  for (int i = 0; i <= 100000; ++i) {
    double a = i * 0.002;
    p.emplace_back((5 + 0.8 * a) * std::cos(a), (5 + 0.8 * a) * std::sin(a), 0);  // spiral, arms 5 mm apart
  }
  auto c = makePolyline(p);
  NearestTracker t(*c);
  std::mt19937 rng(1);
  std::normal_distribution<double> N(0, 0.3);
  for (int i = 0; i < 20000; ++i) {
    Vec3 q = c->point(i * 5.0) + Vec3(N(rng), N(rng), 0);
    ASSERT_EQ(t(q).distance, c->nearest(q).distance) << i;
  }
}

// LinuxCNC's spiral: radius linear in the angle about the centre. Its closed-form
// length against adaptive quadrature of |C'| (to 1e-12 relative, from nearly a
// circle to a strong spiral with a rise), its ends, and the radius halfway.
TEST(Spiral, RadiusIsLinearInTheAngleAndTheLengthIsExact) {
  for (double r1 : {10.0 + 1e-9, 10.0 + 1e-5, 10.02, 14.0, 2.0}) {
    for (double rise : {0.0, 3.0}) {
      ArcSpec s = arcSpec({1, 2, 0}, 10.0, 0.25, -2.5 * kPi);
      s.endRadius = r1;
      s.rise = rise;
      auto c = makeArc(s);
      EXPECT_EQ(c->kind(), "spiral");
      EXPECT_NEAR((c->start() - Vec3(1 + 10 * std::cos(0.25), 2 + 10 * std::sin(0.25), 0)).norm(), 0.0, 1e-12);
      double a1 = 0.25 - 2.5 * kPi;
      EXPECT_NEAR((c->end() - Vec3(1 + r1 * std::cos(a1), 2 + r1 * std::sin(a1), rise)).norm(), 0.0, 1e-12);
      Vec3 mid = c->point(0.5 * c->u1()) - Vec3(1, 2, 0.5 * rise);
      EXPECT_NEAR(mid.norm(), 0.5 * (10.0 + r1), 1e-12);
      double ref = test::referenceLength(*c, c->u1());
      EXPECT_NEAR(c->length(), ref, 1e-12 * ref) << r1 << " " << rise;
      EXPECT_NEAR(c->lengthAt(0.3 * c->u1()), test::referenceLength(*c, 0.3 * c->u1()), 1e-12 * ref);
      EXPECT_NEAR(c->paramAt(c->lengthAt(1.7)), 1.7, 1e-10);
    }
  }
  ArcSpec same = arcSpec({0, 0, 0}, 5.0, 0.0, 1.0);
  same.endRadius = 5.0;
  EXPECT_EQ(makeArc(same)->kind(), "arc");  // equal radii: a circle
}

TEST(ArcBounds, AreTheTightBoxOfTheArc) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 200; ++i) {
    ArcSpec s = arcSpec({U(rng), U(rng), U(rng)}, 1 + U(rng) * 0.5, 3 * U(rng), 7 * U(rng));
    Vec3 a = Vec3(U(rng), U(rng), U(rng)).normalized();
    Vec3 b = a.unitOrthogonal();
    s.e1 = a;
    s.e2 = b;
    s.rise = i % 3 == 0 ? U(rng) : 0.0;
    if (s.sweep == 0) continue;
    auto c = makeArc(s);
    Vec3 lo, hi, slo = Vec3::Constant(1e300), shi = Vec3::Constant(-1e300);
    ASSERT_TRUE(c->bounds(lo, hi));
    for (int k = 0; k <= 20000; ++k) {
      Vec3 p = c->point(c->u1() * k / 20000.0);
      slo = slo.cwiseMin(p);
      shi = shi.cwiseMax(p);
    }
    EXPECT_TRUE((lo.array() <= slo.array() + 1e-12).all() && (hi.array() >= shi.array() - 1e-12).all()) << i;
    if (s.rise == 0.0) {  // exact for plain arcs (the sampled box is within 1e-7 of it)
      EXPECT_LT((lo - slo).cwiseAbs().maxCoeff(), 1e-6) << i;
      EXPECT_LT((hi - shi).cwiseAbs().maxCoeff(), 1e-6) << i;
    }
  }
}

TEST(NearestWithin, IsExactInsideTheRadiusAndAtLeastTheRadiusOutside) {
  for (const auto& nc : test::curveZoo()) {
    const Curve& c = *nc.curve;
    std::mt19937 rng(8);
    for (const Vec3& q : test::queryPoints(c, rng, 20, 10, 2.0)) {
      Nearest full = c.nearest(q);
      Nearest in = c.nearestWithin(q, full.distance * 1.01 + 1e-12);
      EXPECT_EQ(in.distance, full.distance) << nc.name;
      Nearest out = c.nearestWithin(q, full.distance * 0.99);
      EXPECT_GE(out.distance, full.distance * 0.99) << nc.name;
    }
  }
}

TEST(Clone, GivesAnIndependentEqualCurve) {
  for (const auto& nc : test::curveZoo()) {
    std::unique_ptr<Curve> copy = nc.curve->clone();
    EXPECT_EQ(copy->kind(), nc.curve->kind());
    for (double f : {0.0, 0.3, 0.77, 1.0}) {
      double u = nc.curve->u0() + f * (nc.curve->u1() - nc.curve->u0());
      EXPECT_EQ(copy->point(u), nc.curve->point(u)) << nc.name;
    }
    Vec3 q(1.5, -2.5, 0.5);
    EXPECT_EQ(copy->nearest(q).distance, nc.curve->nearest(q).distance) << nc.name;
  }
}

TEST(FactoryErrors, NameTheKeyAndItem) {
  auto expectError = [](auto&& make, const std::string& msg, const std::string& key, int index) {
    try {
      make();
      ADD_FAILURE() << "accepted: " << msg;
    } catch (const GeometryError& e) {
      EXPECT_EQ(e.what(), msg);
      EXPECT_EQ(e.key(), key);
      EXPECT_EQ(e.index(), index);
    }
  };
  expectError([] { makeLine({0, 0, 0}, {0, 0, 0}); }, "to equals from: a line needs two different points", "to", -1);
  expectError([] { makeArc(arcSpec({0, 0, 0}, 0, 0, 1)); }, "radius must be > 0 (got 0)", "radius", -1);
  expectError([] { makeArc(arcSpec({0, 0, 0}, 1, 0, 0)); }, "sweep must be nonzero (got 0)", "sweep", -1);
  expectError(
      [] {
        ArcSpec s = arcSpec({0, 0, 0}, 1, 0, 1);
        s.e2 = Vec3(1, 1, 0);
        makeArc(s);
      },
      "plane axes e1 and e2 must be orthonormal", "plane", -1);
  expectError([] { makeParabola(1, 0, 0, 2, 2); }, "x_to equals x_from: the parabola needs an x range", "x_to", -1);
  expectError([] { makeInvolute({0, 0, 0}, 1, -1, 2); }, "from angle must be >= 0 (got -1 rad)", "from", -1);
  expectError([] { makePolyline({{0, 0, 0}, {1, 0, 0}, {1, 0, 1e-13}}); },
              "points[2] is only 1e-13 mm from points[1]", "points", 2);
  expectError([] { makeBSpline(3, {{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 0, 0}}, {0, 0, 0, 0, 1, 1, 1}); },
              "knots has 7 values; degree 3 with 4 points needs 8", "knots", -1);
  expectError([] { makeNurbs(1, {{0, 0, 0}, {1, 0, 0}}, {1, std::nan("")}, {}); }, "weights[1] = nan must be > 0",
              "weights", 1);
  expectError([] { makeBezier(std::vector<Vec3>(65, Vec3::Zero())); },
              "points: a Bezier curve takes at most 64 points (got 65)", "points", -1);
}

}  // namespace
}  // namespace cl::geo
