// Forward model: closed-form averages against the paper's tables, the time series
// against the closed form, and input validation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cutting/end_mill.h"
#include "helpers.h"
#include "paper_tables.h"

using namespace cl::cutting;
using namespace cl::cutting::testing;

namespace {
constexpr double kPi = std::numbers::pi;
}

TEST(EndMillAverage, Table5ExperimentCoefficientsGiveTable2And3Forces) {
  // seed 003 Tables 2/3 (measured forces) from Table 5's identified K_T, K_R: the
  // coefficients are printed to 4 digits, so the forces agree to about 2e-4 relative.
  for (const auto& row : kTable5) {
    const CuttingTest& t = lee1998Test(row.test);
    Forces f = averageForces(t.cond, Coefficients{row.ktExp * kTableKtUnit, row.krExp});
    EXPECT_NEAR(f.fx, t.fxN, 2e-4 * std::fabs(t.fyN) + 0.06) << "test " << row.test;
    EXPECT_NEAR(f.fy, t.fyN, 2e-4 * std::fabs(t.fyN) + 0.06) << "test " << row.test;
  }
}

TEST(EndMillAverage, Table5CalculatedCoefficientsGiveTable6Forces) {
  // Table 6's "calculated" forces are the forward model at Table 5's LMS A values.
  for (std::size_t i = 0; i < kTable6.size(); ++i) {
    const auto& k = kTable5[i];
    const auto& row = kTable6[i];
    ASSERT_EQ(k.test, row.test);
    Forces f = averageForces(lee1998Test(row.test).cond, Coefficients{k.ktCalc * kTableKtUnit, k.krCalc});
    // Table 6 prints 4 significant digits.
    EXPECT_NEAR(f.fx, row.fxCalc, 3e-4 * std::fabs(row.fyCalc) + 0.06) << "test " << row.test;
    EXPECT_NEAR(f.fy, row.fyCalc, 3e-4 * std::fabs(row.fyCalc) + 0.06) << "test " << row.test;
  }
}

TEST(EndMillAverage, ArcIntegralsOfSlotAndHalfImmersion) {
  CuttingConditions c;
  c.diameterMm = 10;
  c.radialDepthMm = 10;  // slot: psi = pi
  ArcIntegrals a = arcIntegrals(c);
  EXPECT_NEAR(a.sin2, kPi / 2, 1e-15);
  EXPECT_NEAR(a.sinCos, 0.0, 1e-15);
  c.radialDepthMm = 5;  // half immersion: psi = pi / 2
  a = arcIntegrals(c);
  EXPECT_NEAR(a.sin2, kPi / 4, 1e-15);
  EXPECT_NEAR(a.sinCos, 0.5, 1e-15);
  c.mode = MillingMode::Up;
  EXPECT_NEAR(arcIntegrals(c).sinCos, -0.5, 1e-15);
}

TEST(EndMillAverage, SlotForcesAreTheSameDownAndUp) {
  CuttingConditions c;
  c.radialDepthMm = c.diameterMm;
  Coefficients k{2000, 0.4};
  Forces down = averageForces(c, k);
  c.mode = MillingMode::Up;
  Forces up = averageForces(c, k);
  EXPECT_NEAR(down.fx, up.fx, 1e-9);
  EXPECT_NEAR(down.fy, up.fy, 1e-9);
  // Slot: Fx = -c K_R pi/2, Fy = c pi/2 with c = N_f K_T f AD / (2 pi).
  double scale = c.flutes * k.ktNmm2 * c.feedPerToothMm() * c.axialDepthMm / (2 * kPi);
  EXPECT_NEAR(down.fx, -scale * k.kr * kPi / 2, 1e-9);
  EXPECT_NEAR(down.fy, scale * kPi / 2, 1e-9);
}

TEST(EndMillAverage, UpMillingResistsTheFeedDownMillingPullsTheTool) {
  CuttingConditions c;  // 2 mm of a 16 mm cutter: cos psi = 3/4
  Coefficients k{4000, 0.5};
  double psi = std::acos(0.75), s2 = psi / 2 - std::sin(2 * psi) / 4, sc = (1 - 0.75 * 0.75) / 2;
  double scale = 2 * k.ktNmm2 * c.feedPerToothMm() * c.axialDepthMm / (2 * kPi);
  Forces down = averageForces(c, k);
  EXPECT_NEAR(down.fx, scale * (sc - k.kr * s2), 1e-9);
  EXPECT_NEAR(down.fy, scale * (s2 + k.kr * sc), 1e-9);
  EXPECT_GT(down.fx, 0.0);  // climb milling pulls the tool along the feed
  c.mode = MillingMode::Up;
  Forces up = averageForces(c, k);
  EXPECT_NEAR(up.fx, scale * (-sc - k.kr * s2), 1e-9);
  EXPECT_NEAR(up.fy, scale * (s2 - k.kr * sc), 1e-9);
  EXPECT_LT(up.fx, 0.0);  // conventional milling resists it
}

TEST(EndMillSeries, MeanOverARevolutionIsTheClosedFormAverage) {
  for (MillingMode mode : {MillingMode::Down, MillingMode::Up}) {
    for (double rd : {2.0, 8.0, 10.0, 16.0}) {
      CuttingConditions c;
      c.radialDepthMm = rd;
      c.mode = mode;
      c.flutes = 4;
      Coefficients k{4047, 0.5076};
      std::vector<ForceSample> s;
      forceSeries(c, k, 50, 3600, 1, s);
      ASSERT_EQ(s.size(), 3600u);
      double mx = 0, my = 0;
      for (const auto& x : s) mx += x.f.fx / s.size(), my += x.f.fy / s.size();
      Forces avg = averageForces(c, k);
      // Sampling a piecewise-smooth periodic signal with jumps: O(1/N) error.
      double tol = 2e-3 * avg.resultant();
      EXPECT_NEAR(mx, avg.fx, tol) << "rd " << rd;
      EXPECT_NEAR(my, avg.fy, tol) << "rd " << rd;
    }
  }
}

TEST(EndMillSeries, SingleStraightToothMatchesEqs6And7) {
  // No helix, one disc, one flute: at spindle angle theta the tooth is at
  // beta = -theta (mod 2 pi); inside [0, psi] the forces are eq 7 with one element.
  CuttingConditions c;
  c.flutes = 1;
  c.helixDeg = 0;
  c.radialDepthMm = 8;  // psi = 90 deg
  Coefficients k{3000, 0.6};
  EndMillGeometry g(c, 1);
  double f = c.feedPerToothMm();
  double beta = 30.0 * kPi / 180.0;
  Forces fr = g.forces(2 * kPi - beta, k, f);
  double ft = k.ktNmm2 * c.axialDepthMm * f * std::sin(beta);  // eq 4
  double frad = k.kr * ft;                                      // eq 3
  EXPECT_NEAR(fr.fx, -frad * std::sin(beta) + ft * std::cos(beta), 1e-9);  // eq 6a
  EXPECT_NEAR(fr.fy, frad * std::cos(beta) + ft * std::sin(beta), 1e-9);   // eq 6b
  // Outside the arc (beta = 120 deg) there is no force.
  Forces off = g.forces(2 * kPi - 120.0 * kPi / 180.0, k, f);
  EXPECT_EQ(off.fx, 0.0);
  EXPECT_EQ(off.fy, 0.0);
}

TEST(EndMillSeries, HelixSmoothsTheForceWithoutChangingItsMean) {
  CuttingConditions c;
  c.radialDepthMm = 4;
  Coefficients k{4000, 0.5};
  std::vector<ForceSample> straight, helical;
  c.helixDeg = 0;
  forceSeries(c, k, 40, 3600, 1, straight);
  c.helixDeg = 40;
  forceSeries(c, k, 40, 3600, 1, helical);
  auto stats = [](const std::vector<ForceSample>& s, double& mean, double& peak) {
    mean = 0, peak = 0;
    for (const auto& x : s) mean += x.f.fy / s.size(), peak = std::max(peak, x.f.fy);
  };
  double m0, p0, m1, p1;
  stats(straight, m0, p0);
  stats(helical, m1, p1);
  double avg = averageForces(c, k).fy;
  EXPECT_NEAR(m0, avg, 2e-3 * avg);
  EXPECT_NEAR(m1, avg, 2e-3 * avg);
  EXPECT_LT(p1, 0.8 * p0);
}

TEST(EndMillSeries, TimeAndAngleColumns) {
  CuttingConditions c;  // 600 rpm: one revolution is 0.1 s
  std::vector<ForceSample> s;
  forceSeries(c, Coefficients{4000, 0.5}, 10, 360, 2, s);
  ASSERT_EQ(s.size(), 720u);
  EXPECT_DOUBLE_EQ(s[0].tS, 0.0);
  EXPECT_NEAR(s[360].tS, 0.1, 1e-15);
  EXPECT_NEAR(s[359].angleDeg, 359.0, 1e-12);
}

TEST(EndMillValidate, MessagesNameTheQuantity) {
  auto bad = [](auto edit) {
    CuttingConditions c;
    edit(c);
    return errorOf([&] { validate(c); });
  };
  EXPECT_EQ(bad([](CuttingConditions&) {}), "");
  EXPECT_EQ(bad([](CuttingConditions& c) { c.diameterMm = 0; }), "error: diameter must be > 0 mm (got 0)");
  EXPECT_EQ(bad([](CuttingConditions& c) { c.flutes = 0; }), "error: flutes must be a whole number >= 1 (got 0)");
  EXPECT_EQ(bad([](CuttingConditions& c) { c.axialDepthMm = -3; }), "error: axial depth must be > 0 mm (got -3)");
  EXPECT_EQ(bad([](CuttingConditions& c) { c.radialDepthMm = 20; }),
            "error: radial depth 20 mm is larger than the diameter 16 mm");
  EXPECT_EQ(bad([](CuttingConditions& c) { c.helixDeg = 85; }), "error: helix angle must be in [0, 80) degrees (got 85)");
  EXPECT_EQ(bad([](CuttingConditions& c) { c.spindleRpm = NAN; }), "error: spindle speed must be > 0 rpm (got nan)");
  EXPECT_EQ(bad([](CuttingConditions& c) { c.feedMmMin = 0; }), "error: feed must be > 0 mm/min (got 0)");
}
