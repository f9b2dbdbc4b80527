// The parametric contour-error vector (seed 002 eqs 1-4): the exact foot point,
// in 2-D and 3-D, found locally -- it follows the branch of the path the tool is
// on instead of jumping to a nearer far one.
#include <gtest/gtest.h>

#include <numbers>

#include "estimate/parametric.h"
#include "estimate_fixtures.h"

using namespace cl;

TEST(Parametric, EqualsTheExactNearestPointOnA3DBezier) {
  auto bez = geo::makeBezier({Vec3(0, 0, 0), Vec3(10, -20, 5), Vec3(30, 20, -5), Vec3(40, 0, 10)});
  auto run = test::makeRun(*bez, 60, 1e-3, 1200, [](int k) { return 0.3 + 0.2 * std::sin(k / 90.0); },
                           [](int k) { return 0.05 * std::sin(k / 17.0); },
                           [](int k) { return 0.02 * std::cos(k / 23.0); }, 3);
  ParametricEstimator pe;
  pe.reset(test::contextFor(*bez, run, 3));
  int newtonOnly = 0;
  for (const auto& s : run.samples) {
    ContourEstimate e = pe.update(s);
    geo::Nearest nr = bez->nearest(s.pos);
    ASSERT_NEAR(std::fabs(e.eps), nr.distance, 1e-9) << "k=" << s.k;
    ASSERT_NEAR(e.eps, test::realSigned(*bez, s.pos), 1e-9) << "k=" << s.k;
    ASSERT_LT((e.vec - (nr.point - s.pos)).norm(), 1e-8);
    if (!pe.lastUsedBisection()) ++newtonOnly;
  }
  // Warm-started Newton does the work on a smooth curve.
  EXPECT_EQ(newtonOnly, static_cast<int>(run.samples.size()));
}

TEST(Parametric, StaysOnItsBranchOfAHairpin) {
  // Out along y = 0 and back along y = 0.5: a tool 0.3 mm above the outgoing leg
  // is nearer to the return leg (0.2 mm), but its contour error is against the
  // leg it is cutting.
  auto path = geo::makePolyline({Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 0.5, 0), Vec3(0, 0.5, 0)});
  auto run = test::makeRun(*path, 50, 1e-3, 180, [](int) { return 0.5; },
                           [](int k) { return 0.3 * std::min(1.0, k / 60.0); });
  ParametricEstimator pe;
  pe.reset(test::contextFor(*path, run));
  for (const auto& s : run.samples) {
    ContourEstimate e = pe.update(s);
    // Left of travel: negative.
    ASSERT_NEAR(e.eps, -0.3 * std::min(1.0, s.k / 60.0), 1e-12) << "k=" << s.k;
    ASSERT_LT(pe.lastU(), 1.0);  // on the first piece
  }
  EXPECT_NEAR(path->nearest(run.samples.back().pos).distance, 0.2, 1e-12);
}

TEST(Parametric, CornerIsFoundByBisection) {
  // Round an outside corner: the foot point sits on the corner while the tool swings
  // round it, where f = (Q - P) . Q' jumps from - to + and Newton cannot converge.
  auto path = geo::makePolyline({Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 10, 0)});
  ParametricEstimator pe;
  test::SyntheticRun dummy;
  pe.reset(test::contextFor(*path, dummy));
  bool usedBisection = false;
  for (int i = 0; i <= 90; ++i) {
    const double a = -std::numbers::pi / 2 + i * (std::numbers::pi / 2) / 90;  // -90 .. 0 deg
    SampleState s;
    s.pos = Vec3(10 + 0.2 * std::cos(a) - 1e-3 * (i == 0), 0.2 * std::sin(a), 0);
    ContourEstimate e = pe.update(s);
    ASSERT_NEAR(std::fabs(e.eps), path->nearest(s.pos).distance, 1e-9) << i;
    usedBisection = usedBisection || pe.lastUsedBisection();
  }
  EXPECT_TRUE(usedBisection);
}

TEST(Parametric, BeyondTheEndTheEndPointIsTheFoot) {
  auto line = geo::makeLine(Vec3(0, 0, 0), Vec3(10, 0, 0));
  ParametricEstimator pe;
  test::SyntheticRun dummy;
  pe.reset(test::contextFor(*line, dummy));
  for (int i = 0; i <= 30; ++i) {
    SampleState s;
    s.pos = Vec3(9 + 0.1 * i, 0.05, 0);
    ContourEstimate e = pe.update(s);
    const double expect = s.pos.x() <= 10 ? 0.05 : std::hypot(s.pos.x() - 10, 0.05);
    ASSERT_NEAR(std::fabs(e.eps), expect, 1e-12) << i;
  }
}

TEST(Parametric, LeavesTheStationaryStartOfAnInvolute) {
  // The involute's tangent vector vanishes on its base circle (roll angle 0), where
  // f = (Q - P) . Q' is 0 whatever the tool does; the foot must still follow.
  auto inv = geo::makeInvolute(Vec3::Zero(), 10, 0.0, std::numbers::pi);
  auto run = test::makeRun(*inv, 31, 1e-3, 1500, [](int k) { return std::min(0.6, 0.002 * k); },
                           [](int k) { return 0.01 * std::sin(k / 30.0); });
  ParametricEstimator pe;
  pe.reset(test::contextFor(*inv, run));
  for (const auto& s : run.samples) {
    ContourEstimate e = pe.update(s);
    ASSERT_NEAR(std::fabs(e.eps), inv->nearest(s.pos).distance, 1e-9) << "k=" << s.k;
  }
}
