// The knot-point model (seed 001 section IV): start-up cases, the variable window
// that settles to 3 knots, the nearest pair, the memory bound and its accuracy.
#include <gtest/gtest.h>

#include <numbers>

#include "estimate/knot_point.h"
#include "estimate_fixtures.h"

using namespace cl;

namespace {

std::unique_ptr<geo::Curve> circle10() {
  return geo::makeArc({Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 10.0, 0.0, 2 * std::numbers::pi, 0.0});
}

// Indices of the nearest and second-nearest knots among 0..k, by brute force.
std::pair<std::size_t, std::size_t> nearestTwo(const test::SyntheticRun& r, std::size_t k) {
  std::size_t a = 0, b = 0;
  double da = 1e300, db = 1e300;
  const Vec3& p = r.samples[k].pos;
  for (std::size_t i = 0; i <= k; ++i) {
    double d = (r.knots[i] - p).norm();
    if (d < da) {
      b = a;
      db = da;
      a = i;
      da = d;
    } else if (d < db) {
      b = i;
      db = d;
    }
  }
  return {a, b};
}

}  // namespace

TEST(KnotPoint, StartUpCasesOfStep0) {
  auto c = circle10();
  auto run = test::makeRun(*c, 62, 1e-3, 3, [](int) { return 0.0; }, [](int) { return 0.0; });
  KnotPointEstimator kp;
  kp.reset(test::contextFor(*c, run));
  kp.update(run.samples[0]);  // t = 0: P1* = P2* = P*(0)
  EXPECT_EQ(kp.lastP1(), 0);
  EXPECT_EQ(kp.lastP2(), 0);
  EXPECT_EQ(kp.lastWindow(), 1);
  kp.update(run.samples[1]);  // t = T: P1* = P*(0), P2* = P*(T)
  EXPECT_EQ(kp.lastP1(), 0);
  EXPECT_EQ(kp.lastP2(), 1);
  EXPECT_EQ(kp.lastWindow(), 2);
}

TEST(KnotPoint, WindowSettlesToThreeAndFindsTheNearestPair) {
  auto c = circle10();
  // The seed 001 circle: R = 10 mm at 62 mm/s; the tool lags 1.24 mm (f / K_v with
  // K_v = 50 1/s) after a start-up ramp and wanders 10 um across the path.
  auto run = test::makeRun(*c, 62, 1e-3, 900, [](int k) { return 1.24 * std::min(1.0, k / 100.0); },
                           [](int k) { return 0.01 * std::sin(k / 40.0); });
  KnotPointEstimator kp;
  kp.reset(test::contextFor(*c, run));
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    kp.update(run.samples[k]);
    if (k < 2) continue;
    auto [a, b] = nearestTwo(run, k);
    const long long p1 = kp.lastP1(), p2 = kp.lastP2();
    // The nearest knot is one of the pair, the other one is as near as the
    // second-nearest (the two neighbours may tie).
    const Vec3& p = run.samples[k].pos;
    auto d = [&](long long i) { return (run.knots[static_cast<std::size_t>(i)] - p).norm(); };
    const long long other = p1 == static_cast<long long>(a) ? p2 : p1;
    ASSERT_TRUE(p1 == static_cast<long long>(a) || p2 == static_cast<long long>(a)) << "k=" << k;
    ASSERT_NEAR(d(other), d(static_cast<long long>(b)), 1e-12) << "k=" << k;
    ASSERT_EQ(p1, p2 + 1);
    if (k > 120) {
      ASSERT_EQ(kp.lastWindow(), 3) << "k=" << k;
    }
  }
}

TEST(KnotPoint, ErrorIsBoundedByTheChordSagitta) {
  auto c = circle10();
  // 1.271 mm = 20.5 knots behind: the tool sits mid-way between two knots.
  auto run = test::makeRun(*c, 62, 1e-3, 900, [](int) { return 1.271; }, [](int k) { return 0.02 * std::sin(k / 40.0); });
  auto kp = test::make("knot_point");
  kp->reset(test::contextFor(*c, run));
  const double sagitta = 0.062 * 0.062 / (8 * 10);  // chord between knots, seed 001 Fig. 6
  double worst = 0;
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    double eps = kp->update(run.samples[k]).eps;
    if (k < 2) continue;
    worst = std::max(worst, std::fabs(eps - test::realSigned(*c, run.samples[k].pos)));
  }
  EXPECT_LT(worst, 1.05 * sagitta);
  EXPECT_GT(worst, 0.5 * sagitta);  // the chord really is not the arc
}

TEST(KnotPoint, WindowWidensOnASuddenLagAndSettlesAgain) {
  auto line = geo::makeLine(Vec3(0, 0, 0), Vec3(100, 0, 0));
  // The tool drops from 1 mm to 3 mm behind at k = 300: 2 mm = 40 knots at 50 mm/s.
  auto run = test::makeRun(*line, 50, 1e-3, 400, [](int k) { return k < 300 ? 1.0 : 3.0; },
                           [](int) { return 0.0; });
  KnotPointEstimator kp;
  kp.reset(test::contextFor(*line, run));
  for (int k = 0; k < 400; ++k) {
    kp.update(run.samples[k]);
    if (k == 299) {
      EXPECT_EQ(kp.lastWindow(), 3);
    } else if (k == 300) {
      EXPECT_GE(kp.lastWindow(), 41);
    } else if (k >= 302) {
      ASSERT_EQ(kp.lastWindow(), 3) << "k=" << k;
    }
  }
}

TEST(KnotPoint, MemoryBoundsTheWalkBack) {
  auto line = geo::makeLine(Vec3(0, 0, 0), Vec3(100, 0, 0));
  auto run = test::makeRun(*line, 50, 1e-3, 300, [](int k) { return k < 200 ? 0.2 : 3.0; },
                           [](int) { return 0.1; });
  KnotPointEstimator kp(8);
  kp.reset(test::contextFor(*line, run));
  for (int k = 0; k < 300; ++k) {
    ContourEstimate e = kp.update(run.samples[k]);
    ASSERT_LE(kp.lastWindow(), 8);
    ASSERT_GE(kp.lastP2(), kp.knotsStored() - 8);
    // On a line any two knots give the exact error.
    if (k >= 2) {
      ASSERT_NEAR(e.eps, -0.1, 1e-12);
    }
  }
}

TEST(KnotPoint, RepeatedKnotsAreNotStored) {
  auto line = geo::makeLine(Vec3(0, 0, 0), Vec3(1, 1, 0));
  // 1.414 mm at 50 mm/s: the reference reaches the end after 29 samples and stays.
  auto run = test::makeRun(*line, 50, 1e-3, 80, [](int) { return 0.3; }, [](int) { return 0.05; });
  KnotPointEstimator kp;
  kp.reset(test::contextFor(*line, run));
  for (const auto& s : run.samples) {
    ContourEstimate e = kp.update(s);
    if (s.k >= 2) {
      ASSERT_NEAR(e.eps, test::realSigned(*line, s.pos), 1e-12) << s.k;
    }
  }
  EXPECT_EQ(kp.knotsStored(), 30);
}
