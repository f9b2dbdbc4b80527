// Identification of (K_T, K_R) from one test's average forces.
#include <gtest/gtest.h>

#include <cmath>

#include "cutting/identify.h"
#include "helpers.h"
#include "paper_tables.h"

using namespace cl::cutting;
using namespace cl::cutting::testing;

TEST(Identify, SharedDataReproducesTable5ExperimentColumns) {
  // Table 5's experiment columns, 4 digits: within one unit of the last digit (the
  // forces of Tables 2/3 are themselves rounded to 4 digits).
  for (const auto& row : kTable5) {
    const CuttingTest& t = lee1998Test(row.test);
    Identification id = identify(t.cond, t.fxN, t.fyN);
    ASSERT_TRUE(id.physical) << row.test;
    EXPECT_NEAR(id.k.ktNmm2 / kTableKtUnit, row.ktExp, 1e-4) << "test " << row.test;
    EXPECT_NEAR(id.k.kr, row.krExp, 1e-4) << "test " << row.test;
  }
}

TEST(Identify, Test1InOurUnits) {
  // 0.4047e10 N/m^2 = 4047 N/mm^2 (2 flutes, f = 85 / (600 * 2) mm/tooth).
  const CuttingTest& t = lee1998Test(1);
  EXPECT_NEAR(t.cond.feedPerToothMm(), 85.0 / 1200.0, 1e-15);
  Identification id = identify(t.cond, t.fxN, t.fyN);
  EXPECT_NEAR(id.k.ktNmm2, 4047, 0.5);
  EXPECT_NEAR(id.k.kr, 0.5076, 5e-5);
}

TEST(Identify, RoundTripThroughTheForwardModel) {
  for (MillingMode mode : {MillingMode::Down, MillingMode::Up}) {
    for (double rd : {0.5, 2.0, 7.9, 8.0, 12.0, 16.0}) {
      CuttingConditions c;
      c.radialDepthMm = rd;
      c.mode = mode;
      c.flutes = 3;
      Coefficients k{2345.6, 0.37};
      Forces f = averageForces(c, k);
      Identification id = identify(c, f.fx, f.fy);
      ASSERT_TRUE(id.physical) << rd;
      EXPECT_NEAR(id.k.ktNmm2, k.ktNmm2, 1e-9 * k.ktNmm2) << rd;
      EXPECT_NEAR(id.k.kr, k.kr, 1e-12) << rd;
    }
  }
}

TEST(Identify, EveryPublishedTestIsPhysicalAndRoundTrips) {
  for (const auto& t : lee1998Tests().tests) {
    Identification id = identify(t.cond, t.fxN, t.fyN);
    ASSERT_TRUE(id.physical) << t.id;
    Forces f = averageForces(t.cond, id.k);
    EXPECT_NEAR(f.fx, t.fxN, 1e-9 * std::fabs(t.fyN)) << t.id;
    EXPECT_NEAR(f.fy, t.fyN, 1e-9 * std::fabs(t.fyN)) << t.id;
  }
}

TEST(Identify, ReportsWhenNoPhysicalSolutionExists) {
  CuttingConditions c;  // down milling, 2 of 16 mm
  Identification neg = identify(c, -300, -400);
  EXPECT_FALSE(neg.physical);
  EXPECT_LT(neg.k.ktNmm2, 0);
  EXPECT_EQ(neg.reason, "the forces need K_T <= 0 (no positive specific cutting force explains them)");
  // Fx large against Fy: the radial force would have to pull the tool in.
  Identification kr = identify(c, 500, 50);
  EXPECT_FALSE(kr.physical);
  EXPECT_GT(kr.k.ktNmm2, 0);
  EXPECT_LT(kr.k.kr, 0);
  EXPECT_NEAR(kr.k.kr, -0.39748, 1e-5);
  EXPECT_EQ(kr.reason, "the forces need K_R = -0.3975 < 0 (a radial force pulling the tool into the work)");
}
