// nearestFrom along a simulated run gives exactly the global answer.
#include <gtest/gtest.h>

#include <cmath>

#include "geo_test_util.h"

namespace cl::geo {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Tool positions that follow the path with a lag (in mm of arc length) and noise
// across it, like a servo run.
std::vector<Vec3> run(const Curve& c, int samples, double lag, double noise, std::mt19937& rng) {
  std::normal_distribution<double> N(0, 1);
  std::vector<Vec3> out;
  double L = c.length();
  for (int i = 0; i < samples; ++i) {
    double s = std::max(0.0, L * i / (samples - 1.0) - lag);
    Vec3 p = c.point(c.paramAt(s));
    Vec3 off(N(rng), N(rng), c.dim() == 3 ? N(rng) : 0.0);
    out.push_back(p + noise * off);
  }
  return out;
}

void expectTrackedEqualsGlobal(const Curve& c, const std::vector<Vec3>& qs, const std::string& name) {
  NearestTracker track(c);
  for (std::size_t i = 0; i < qs.size(); ++i) {
    Nearest t = track(qs[i]);
    Nearest g = c.nearest(qs[i]);
    ASSERT_EQ(t.distance, g.distance) << name << " sample " << i;
    // Same point; the parameter may differ only where the same point recurs
    // (seam of a closed curve, a circle run twice).
    EXPECT_NEAR((t.point - g.point).norm(), 0.0, 1e-9) << name << " sample " << i;
  }
}

class TrackingRun : public ::testing::TestWithParam<test::NamedCurve> {};

TEST_P(TrackingRun, LagAndNoiseEqualsGlobalSearch) {
  const Curve& c = *GetParam().curve;
  std::mt19937 rng(99);
  expectTrackedEqualsGlobal(c, run(c, 3000, 0.3, 0.02, rng), GetParam().name);
  expectTrackedEqualsGlobal(c, run(c, 500, 2.0, 1.0, rng), GetParam().name + " (large errors)");
}

TEST_P(TrackingRun, JumpsAnywhereStillEqualGlobal) {
  // The tool position jumps between unrelated places: the hint is then useless and
  // the tracked search must still be exact.
  const Curve& c = *GetParam().curve;
  std::mt19937 rng(5);
  expectTrackedEqualsGlobal(c, test::queryPoints(c, rng, 200, 50, 3.0), GetParam().name);
}

INSTANTIATE_TEST_SUITE_P(EveryType, TrackingRun, ::testing::ValuesIn(test::curveZoo()),
                         [](const auto& p) { return p.param.name; });

TEST(Tracking, AcrossTheSeamOfClosedCurves) {
  ArcSpec s;
  s.center = {1, 1, 0};
  s.radius = 5;
  s.start = 0.7;
  s.sweep = 2 * kPi;
  std::vector<std::shared_ptr<const Curve>> closed{
      makeArc(s), test::nurbsCircle({1, 1, 0}, 5),
      makeBezier({{0, 0, 0}, {50, -200, 0}, {150, 200, 0}, {0, 0, 0}})};
  for (const auto& c : closed) {
    ASSERT_TRUE(c->closed());
    // A run over the last 20% and on past the seam into the first 20%: the tool
    // crosses the start point while the tracker's hint is near the end.
    std::vector<Vec3> qs;
    double L = c->length();
    for (int i = 0; i <= 400; ++i) {
      double s0 = std::fmod(0.8 * L + 0.4 * L * i / 400.0, L);
      Vec3 p = c->point(c->paramAt(s0));
      qs.push_back(p + Vec3(0.01 * std::sin(i * 0.37), 0.01 * std::cos(i * 0.51), 0));
    }
    expectTrackedEqualsGlobal(*c, qs, std::string(c->kind()));
    // Tracked parameters are continuous across the seam only in distance; check
    // the parameter jumps from near the end to near the start.
    NearestTracker t(*c);
    double uLast = t(qs[100]).u;
    double uNext = t(qs[300]).u;
    EXPECT_GT(uLast, c->u0() + 0.5 * (c->u1() - c->u0()));
    EXPECT_LT(uNext, c->u0() + 0.5 * (c->u1() - c->u0()));
  }
}

TEST(Tracking, CircleRunTwiceKeepsToTheCurrentTurn) {
  ArcSpec s;
  s.radius = 4;
  s.sweep = 2 * 2 * kPi;
  auto c = makeArc(s);
  NearestTracker t(*c);
  double prev = 0;
  for (int i = 0; i <= 1000; ++i) {
    double u = c->u1() * i / 1000.0;
    Nearest n = t(c->point(u) * 1.001);
    EXPECT_NEAR(n.u, u, 1e-9) << i;  // the same point recurs at u +- 2 pi; the run's turn wins
    EXPECT_GE(n.u, prev - 1e-12);
    prev = n.u;
  }
}

}  // namespace
}  // namespace cl::geo
