// Douglas–Peucker decimation with per-point tolerance (widgets/view3d/decimate.h).
#include "decimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace v3 = cl::gui::view3d;

namespace {

struct Poly {
  std::vector<double> xyz;
  std::vector<float> invTol;
  std::size_t n() const { return xyz.size() / 3; }
  void add(double x, double y, double z, float tol = 0.01F) {
    xyz.insert(xyz.end(), {x, y, z});
    invTol.push_back(1.0F / tol);
  }
};

// Distance of point p to segment a-b.
double segDist(const double* p, const double* a, const double* b) {
  double d[3], q[3];
  for (int k = 0; k < 3; ++k) {
    d[k] = b[k] - a[k];
    q[k] = p[k] - a[k];
  }
  const double l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  double t = l2 > 0 ? (q[0] * d[0] + q[1] * d[1] + q[2] * d[2]) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  double r2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double r = q[k] - t * d[k];
    r2 += r * r;
  }
  return std::sqrt(r2);
}

}  // namespace

TEST(Decimate, CollinearPointsKeepOnlyTheEnds) {
  Poly p;
  for (int i = 0; i <= 1000; ++i) {
    p.add(0.1 * i, 0.05 * i, -0.02 * i);
  }
  std::vector<std::uint32_t> keep;
  v3::DecimateScratch s;
  v3::decimatePolyline(p.xyz.data(), p.invTol.data(), nullptr, 0, p.n(), keep, s);
  EXPECT_EQ(keep, (std::vector<std::uint32_t>{0, 1000}));
}

TEST(Decimate, CornerIsKept) {
  Poly p;
  for (int i = 0; i <= 100; ++i) p.add(i, 0, 0);
  for (int i = 1; i <= 100; ++i) p.add(100, i, 0);
  std::vector<std::uint32_t> keep;
  v3::DecimateScratch s;
  v3::decimatePolyline(p.xyz.data(), p.invTol.data(), nullptr, 0, p.n(), keep, s);
  EXPECT_EQ(keep, (std::vector<std::uint32_t>{0, 100, 200}));
}

TEST(Decimate, TurnBackPointIsKept) {
  // Out along x and back: every point lies on the infinite line through the ends, but
  // the far end of the excursion is 50 from the chord as a segment.
  Poly p;
  for (int i = 0; i <= 50; ++i) p.add(i, 0, 0);
  for (int i = 49; i >= 0; --i) p.add(i, 0, 0);
  std::vector<std::uint32_t> keep;
  v3::DecimateScratch s;
  v3::decimatePolyline(p.xyz.data(), p.invTol.data(), nullptr, 0, p.n(), keep, s);
  EXPECT_EQ(keep, (std::vector<std::uint32_t>{0, 50, 100}));
}

TEST(Decimate, EveryDroppedPointIsWithinItsToleranceOfTheResult) {
  // A 3-turn helix with a tolerance of 1 µm in one region and 0.1 mm elsewhere.
  Poly p;
  const int n = 30000;
  for (int i = 0; i < n; ++i) {
    const double a = 6 * std::numbers::pi * i / (n - 1);
    const float tol = (i > 10000 && i < 12000) ? 1e-3F : 0.1F;
    p.add(10 * std::cos(a), 10 * std::sin(a), 0.001 * i, tol);
  }
  std::vector<std::uint32_t> keep;
  v3::DecimateScratch s;
  v3::decimatePolyline(p.xyz.data(), p.invTol.data(), nullptr, 0, p.n(), keep, s);
  ASSERT_GE(keep.size(), 2U);
  EXPECT_EQ(keep.front(), 0U);
  EXPECT_EQ(keep.back(), static_cast<std::uint32_t>(n - 1));
  EXPECT_LT(keep.size(), 3000U);  // far fewer than 30,000
  std::size_t fineKept = 0;
  for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
    ASSERT_LT(keep[k], keep[k + 1]);
    fineKept += (keep[k] > 10000 && keep[k] < 12000) ? 1 : 0;
    for (std::uint32_t i = keep[k] + 1; i < keep[k + 1]; ++i) {
      const double d = segDist(&p.xyz[3 * i], &p.xyz[3 * keep[k]], &p.xyz[3 * keep[k + 1]]);
      ASSERT_LE(d, 1.0 / p.invTol[i] * (1 + 1e-9)) << "point " << i;
    }
  }
  // Chord error of a circle of radius 10 is L^2 / 80: 1 µm needs steps of about 0.28 mm
  // in the fine region (2000 samples spanning 12.6 mm) -> at least 40 points there.
  EXPECT_GT(fineKept, 40U);
}

TEST(Decimate, ValueStepKeepsItsNeighbours) {
  Poly p;
  std::vector<double> v;
  for (int i = 0; i <= 100; ++i) {
    p.add(i, 0, 0);
    v.push_back(i < 60 ? 0.0 : 1.0);
  }
  std::vector<std::uint32_t> keep;
  v3::DecimateScratch s;
  v3::decimatePolyline(p.xyz.data(), p.invTol.data(), v.data(), 1 / 0.05, p.n(), keep, s);
  EXPECT_EQ(keep, (std::vector<std::uint32_t>{0, 59, 60, 100}));
  // Without the value criterion the line is just its ends.
  v3::decimatePolyline(p.xyz.data(), p.invTol.data(), v.data(), 0, p.n(), keep, s);
  EXPECT_EQ(keep, (std::vector<std::uint32_t>{0, 100}));
}

TEST(Decimate, BlocksKeepTheirBoundaries) {
  Poly p;
  for (int i = 0; i < 10; ++i) p.add(i, 0, 0);
  std::vector<std::uint32_t> keep;
  v3::DecimateScratch s;
  v3::decimatePolyline(p.xyz.data(), p.invTol.data(), nullptr, 0, p.n(), keep, s, 4);
  EXPECT_EQ(keep, (std::vector<std::uint32_t>{0, 4, 8, 9}));
}

TEST(Decimate, TinyInputs) {
  Poly p;
  std::vector<std::uint32_t> keep{7};
  v3::DecimateScratch s;
  v3::decimatePolyline(p.xyz.data(), p.invTol.data(), nullptr, 0, 0, keep, s);
  EXPECT_TRUE(keep.empty());
  p.add(1, 2, 3);
  v3::decimatePolyline(p.xyz.data(), p.invTol.data(), nullptr, 0, 1, keep, s);
  EXPECT_EQ(keep, (std::vector<std::uint32_t>{0}));
  // A tool standing still: all points equal, only the ends remain.
  for (int i = 0; i < 5; ++i) p.add(1, 2, 3);
  v3::decimatePolyline(p.xyz.data(), p.invTol.data(), nullptr, 0, p.n(), keep, s);
  EXPECT_EQ(keep, (std::vector<std::uint32_t>{0, 5}));
}
