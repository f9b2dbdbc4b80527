// The exact minimum-zone circle against constructed cases whose zone is known.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "analysis/circle_fit.h"
#include "analysis/min_zone.h"

using namespace cl::analysis;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Deterministic uniform numbers in [-1, 1).
struct Lcg {
  std::uint64_t s = 12345;
  double next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * 0x1.0p-53 * 2 - 1;
  }
};

double widthAbout(const std::vector<double>& x, const std::vector<double>& y, double cx, double cy) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = std::hypot(x[i] - cx, y[i] - cy);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  return hi - lo;
}

}  // namespace

TEST(MinZone, FourAlternatingPointsDefineTheZone) {
  // Outer points at 10 and 190 deg, inner at 100 and 280 deg about (3, -2); every
  // other point strictly inside the zone. The crossing criterion makes (3, -2) with
  // width 2h the minimum zone; the least-squares centre is elsewhere.
  const double cx = 3, cy = -2, R = 10, h = 0.01;
  std::vector<double> x, y;
  auto put = [&](double deg, double r) {
    x.push_back(cx + r * std::cos(deg * kDeg));
    y.push_back(cy + r * std::sin(deg * kDeg));
  };
  put(10, R + h);
  put(100, R - h);
  put(190, R + h);
  put(280, R - h);
  Lcg g;
  for (int i = 0; i < 2000; ++i) {
    const double a = 180 * (g.next() + 1);
    // Skewed inside the zone so that the LSQ centre moves off (3, -2).
    const double d = a < 120 ? 0.9 * h * std::fabs(g.next()) : 0.9 * h * g.next();
    put(a, R + d);
  }
  const auto lsq = fitCircle(x.data(), y.data(), x.size());
  ASSERT_TRUE(lsq.has_value());
  EXPECT_GT(std::hypot(lsq->cx - cx, lsq->cy - cy), 1e-4);
  const MinZoneCircle mz = minZoneCircle(x.data(), y.data(), x.size(), lsq->cx, lsq->cy);
  ASSERT_TRUE(mz.ok);
  EXPECT_NEAR(mz.cx, cx, 1e-10);
  EXPECT_NEAR(mz.cy, cy, 1e-10);
  EXPECT_NEAR(mz.width(), 2 * h, 1e-11);
  EXPECT_NEAR(mz.rIn, R - h, 1e-10);
  EXPECT_LT(mz.width(), widthAbout(x, y, lsq->cx, lsq->cy));
}

TEST(MinZone, EllipseZoneIsItsAxisDifference) {
  // Points of an ellipse with semi-axes R + e and R - e: about its centre the radii
  // run from R - e to R + e, and by symmetry no other centre does better.
  const double R = 50, e = 0.004;
  std::vector<double> x, y;
  for (int k = 0; k < 3600; ++k) {
    const double t = k * 0.1 * kDeg;
    x.push_back(7 + (R + e) * std::cos(t));
    y.push_back(1 + (R - e) * std::sin(t));
  }
  const MinZoneCircle mz = minZoneCircle(x.data(), y.data(), x.size(), 7.01, 0.99);
  ASSERT_TRUE(mz.ok);
  EXPECT_NEAR(mz.cx, 7, 1e-9);
  EXPECT_NEAR(mz.cy, 1, 1e-9);
  EXPECT_NEAR(mz.width(), 2 * e, 1e-12);
}

TEST(MinZone, NoNearbyCentreGivesANarrowerZone) {
  // Irregular data (three harmonics and noise): the found centre is a local minimum
  // of the zone width, and never wider than the least-squares zone.
  const double R = 25;
  std::vector<double> x, y;
  Lcg g;
  for (int k = 0; k < 5000; ++k) {
    const double t = 2 * std::numbers::pi * k / 5000;
    const double r = R + 0.003 * std::sin(2 * t + 0.4) + 0.002 * std::cos(3 * t) + 0.001 * std::sin(5 * t) +
                     0.0005 * g.next();
    x.push_back(r * std::cos(t) + 0.01);
    y.push_back(r * std::sin(t) - 0.02);
  }
  const auto lsq = fitCircle(x.data(), y.data(), x.size());
  const MinZoneCircle mz = minZoneCircle(x.data(), y.data(), x.size(), lsq->cx, lsq->cy);
  ASSERT_TRUE(mz.ok);
  const double w = mz.width();
  EXPECT_NEAR(w, widthAbout(x, y, mz.cx, mz.cy), 1e-15);
  EXPECT_LE(w, widthAbout(x, y, lsq->cx, lsq->cy));
  for (int k = 0; k < 16; ++k) {
    const double a = k * 22.5 * kDeg;
    for (double step : {1e-6, 1e-5, 1e-4})
      EXPECT_GE(widthAbout(x, y, mz.cx + step * std::cos(a), mz.cy + step * std::sin(a)), w * (1 - 1e-12))
          << "direction " << k << " step " << step;
  }
}

TEST(MinZone, TooFewPoints) {
  std::vector<double> x = {0, 1, 0}, y = {1, 0, -1};
  EXPECT_FALSE(minZoneCircle(x.data(), y.data(), x.size(), 0, 0).ok);
}
