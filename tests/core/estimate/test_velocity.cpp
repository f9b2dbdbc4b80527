// Chuang & Liu's velocity model (seed 001 eqs 13-21, eqs 20-21 corrected).
#include <gtest/gtest.h>

#include "estimate_fixtures.h"

using namespace cl;

TEST(Velocity, IsTheErrorAcrossTheMeanUnitVelocity) {
  auto line = geo::makeLine(Vec3(0, 0, 0), Vec3(10, 0, 0));
  auto est = test::make("velocity");
  test::SyntheticRun dummy;
  est->reset(test::contextFor(*line, dummy));
  SampleState s;
  s.refVel = Vec3(30, 10, 0);
  s.vel = Vec3(20, -5, 0);
  s.err = Vec3(0.7, -0.2, 0);
  ContourEstimate e = est->update(s);
  const Vec3 vbar = (s.refVel + s.vel).normalized();  // eq 14
  // eqs 18-19: E_c = E - (E . vbar) vbar.
  const Vec3 ec = s.err - s.err.dot(vbar) * vbar;
  EXPECT_NEAR(e.vec.x(), ec.x(), 1e-15);
  EXPECT_NEAR(e.vec.y(), ec.y(), 1e-15);
  // Corrected eq 21 is e_x vbar_y - e_y vbar_x with Chuang's gains (vbar_y, -vbar_x);
  // we report the opposite sign with the opposite gains (SPEC section 9).
  EXPECT_NEAR(e.eps, -(s.err.x() * vbar.y() - s.err.y() * vbar.x()), 1e-15);
  EXPECT_NEAR(e.dir.x(), -vbar.y(), 1e-15);
  EXPECT_NEAR(e.dir.y(), vbar.x(), 1e-15);
  EXPECT_NEAR(e.eps * e.dir.x(), ec.x(), 1e-15);
}

TEST(Velocity, ExactOnALineWhenTheToolMovesAlongIt) {
  auto line = geo::makeLine(Vec3(0, 0, 0), Vec3(30, 40, 0));
  auto run = test::makeRun(*line, 50, 1e-3, 400, [](int) { return 1.0; }, [](int) { return -0.04; });
  auto est = test::make("velocity");
  est->reset(test::contextFor(*line, run));
  for (const auto& s : run.samples) {
    ContourEstimate e = est->update(s);
    if (s.k < 30) continue;  // tool still at the start, then starting: vbar differs
    ASSERT_NEAR(e.eps, 0.04, 1e-12) << s.k;  // right of travel: positive
  }
}

TEST(Velocity, NotExactWhileTheToolCrossesTheLine) {
  // A tool drifting sideways has a velocity off the path direction: the model then
  // projects across the wrong direction (seed 001 section IV: its accuracy depends
  // on the axis controllers).
  auto line = geo::makeLine(Vec3(0, 0, 0), Vec3(30, 0, 0));
  auto run = test::makeRun(*line, 50, 1e-3, 400, [](int) { return 1.0; }, [](int k) { return 0.2 * std::sin(k / 10.0); });
  auto est = test::make("velocity");
  est->reset(test::contextFor(*line, run));
  double worst = 0;
  for (const auto& s : run.samples) {
    const double eps = est->update(s).eps;
    if (s.k > 30) worst = std::max(worst, std::fabs(eps - test::realSigned(*line, s.pos)));
  }
  EXPECT_GT(worst, 1e-3);
}

TEST(Velocity, AtRestFallsBackToThePathTangent) {
  auto line = geo::makeLine(Vec3(0, 0, 0), Vec3(0, 10, 0));  // travel +y: left normal -x
  auto est = test::make("velocity");
  test::SyntheticRun dummy;
  est->reset(test::contextFor(*line, dummy));
  SampleState s;
  s.refU = 0.5;
  s.err = Vec3(0.3, 0.1, 0);
  ContourEstimate e = est->update(s);
  EXPECT_DOUBLE_EQ(e.eps, -0.3);
}
