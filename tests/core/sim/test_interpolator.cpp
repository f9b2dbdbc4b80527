// The interpolator: knot spacing, profile limits, exact end point.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/curves.h"
#include "motion/interpolator.h"

using namespace cl;
using namespace cl::motion;
using geo::Vec3;

namespace {
std::unique_ptr<geo::Curve> circle(double R, double turns = 1) {
  geo::ArcSpec a;
  a.radius = R;
  a.sweep = 2 * std::numbers::pi * turns;
  return geo::makeArc(a);
}
}  // namespace

TEST(Interpolator, ConstantFeedStepsAreExactlyFTAlongTheCurve) {
  auto c = circle(10);
  InterpolatorSettings st;
  st.feed = 62;
  ReferencePath r = interpolate(*c, st, 1e-3);
  ASSERT_GT(r.size(), 100u);
  const double ds = 62 * 1e-3;
  for (std::size_t k = 1; k + 1 < r.size(); ++k) {
    ASSERT_NEAR(r.s[k] - r.s[k - 1], ds, 1e-9 * ds) << k;
    // The chord of an arc step: 2 R sin(ds / 2R).
    ASSERT_NEAR((r.p[k] - r.p[k - 1]).norm(), 2 * 10 * std::sin(ds / 20), 1e-12) << k;
  }
  // Last knot on the end point exactly; its step is the remainder.
  EXPECT_EQ(r.u.back(), c->u1());
  EXPECT_LE((r.p.back() - c->end()).norm(), 1e-12);
  EXPECT_LE(r.s.back() - r.s[r.size() - 2], ds + 1e-12);
  // Reference velocity is the feed along the tangent.
  EXPECT_NEAR(r.vel[5].norm(), 62, 1e-9);
  EXPECT_NEAR(r.acc[5].norm(), 62 * 62 / 10.0, 1e-6);  // v^2 / R
}

TEST(Interpolator, TrapezoidRespectsAccelerationAndStartsAndEndsAtRest) {
  auto c = geo::makeLine(Vec3(0, 0, 0), Vec3(50, 0, 0));
  InterpolatorSettings st;
  st.feed = 100;
  st.limits.profile = Profile::Trapezoid;
  st.limits.accel = 800;
  const double T = 1e-3;
  ReferencePath r = interpolate(*c, st, T);
  double vmax = 0;
  for (std::size_t k = 2; k < r.size(); ++k) {
    double a = (r.s[k] - 2 * r.s[k - 1] + r.s[k - 2]) / (T * T);
    ASSERT_LE(std::fabs(a), 800 * (1 + 1e-6)) << k;
    vmax = std::max(vmax, (r.s[k] - r.s[k - 1]) / T);
  }
  EXPECT_NEAR(vmax, 100, 0.5);
  EXPECT_NEAR(r.s[1] - r.s[0], 0.5 * 800 * T * T, 1e-12);
  EXPECT_EQ(r.p.back(), c->end());
  // Expected duration: accel + cruise + decel = v/a + (L - v^2/a)/v + v/a.
  double expected = 100.0 / 800 + (50 - 100.0 * 100 / 800) / 100;
  expected += 100.0 / 800;
  EXPECT_NEAR(r.t.back(), expected, T);
}

TEST(Interpolator, SCurveRespectsJerk) {
  auto c = geo::makeLine(Vec3(0, 0, 0), Vec3(30, 40, 0));
  InterpolatorSettings st;
  st.feed = 80;
  st.limits.profile = Profile::SCurve;
  st.limits.accel = 1000;
  st.limits.jerk = 20000;
  const double T = 1e-3;
  ReferencePath r = interpolate(*c, st, T);
  for (std::size_t k = 3; k < r.size(); ++k) {
    double a = (r.s[k] - 2 * r.s[k - 1] + r.s[k - 2]) / (T * T);
    double j = (r.s[k] - 3 * r.s[k - 1] + 3 * r.s[k - 2] - r.s[k - 3]) / (T * T * T);
    ASSERT_LE(std::fabs(a), 1000 * (1 + 1e-6)) << k;
    ASSERT_LE(std::fabs(j), 20000 * (1 + 1e-6)) << k;
  }
  EXPECT_EQ(r.p.back(), c->end());
}

TEST(Interpolator, ShortMoveNeverReachesFeed) {
  // Triangular profile: the peak speed is sqrt(a L).
  auto c = geo::makeLine(Vec3(0, 0, 0), Vec3(2, 0, 0));
  InterpolatorSettings st;
  st.feed = 100;
  st.limits.profile = Profile::Trapezoid;
  st.limits.accel = 500;
  ReferencePath r = interpolate(*c, st, 1e-4);
  double vmax = 0;
  for (std::size_t k = 1; k < r.size(); ++k) vmax = std::max(vmax, (r.s[k] - r.s[k - 1]) / 1e-4);
  EXPECT_NEAR(vmax, std::sqrt(500 * 2.0), 0.1);
}

TEST(Interpolator, PiecewiseFeedsOfACompositeAreFollowed) {
  std::vector<std::unique_ptr<geo::Curve>> pieces;
  pieces.push_back(geo::makeLine(Vec3(0, 0, 0), Vec3(10, 0, 0)));
  pieces.push_back(geo::makeLine(Vec3(10, 0, 0), Vec3(20, 0, 0)));
  std::vector<geo::SegmentInfo> info(2);
  info[0].feed_mm_s = 10;
  info[1].feed_mm_s = 40;
  auto c = geo::makeComposite(std::move(pieces), info);
  InterpolatorSettings st;
  st.feed = 99;
  ReferencePath r = interpolate(*c, st, 1e-3);
  EXPECT_NEAR(r.s[10] - r.s[9], 0.010, 1e-12);
  std::size_t k = r.size() - 10;
  EXPECT_NEAR(r.s[k] - r.s[k - 1], 0.040, 1e-12);
  EXPECT_NEAR(r.t.back(), 1.0 + 0.25, 2e-3);
}

TEST(Interpolator, TaylorStepsOnABezierKeepTheFeedAndChordBounded) {
  auto c = geo::makeBezier({Vec3(0, 0, 0), Vec3(50, -200, 0), Vec3(150, 200, 0), Vec3(0, 0, 0)});
  for (StepMode mode : {StepMode::Taylor1, StepMode::Taylor2}) {
    InterpolatorSettings st;
    st.feed = 60;
    st.mode = mode;
    ReferencePath r = interpolate(*c, st, 1e-3);
    double worst = 0;
    for (std::size_t k = 1; k + 1 < r.size(); ++k)
      worst = std::max(worst, std::fabs((r.s[k] - r.s[k - 1]) / 0.06 - 1));
    // Second order removes the first-order feed error of parametric stepping.
    EXPECT_LT(worst, mode == StepMode::Taylor1 ? 0.05 : 1e-3);
    EXPECT_EQ(r.p.back(), c->end());
  }
  InterpolatorSettings st;
  st.feed = 2000;  // 2 mm steps: chord errors well above 1 um without the limit
  st.chordTolerance = 1e-3;
  ReferencePath r = interpolate(*c, st, 1e-3);
  EXPECT_LE(r.maxChordError, 1e-3 * (1 + 1e-6));
}

TEST(Interpolator, BadSettingsAreRejected) {
  auto c = circle(5);
  InterpolatorSettings st;
  EXPECT_THROW(interpolate(*c, st, 0.0), std::invalid_argument);
  st.feed = 0;
  EXPECT_THROW(interpolate(*c, st, 1e-3), std::invalid_argument);
}
