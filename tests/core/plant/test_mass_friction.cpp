// Mass with friction (seed 000 eqs 18-19): units, stiction, Stribeck law, energy.
#include <gtest/gtest.h>

#include <cmath>

#include "plant/mass_friction_plant.h"
#include "plant_test_util.h"

using namespace cl;
using cl::test::relErr;

namespace {

// Seed 000 Table 1, X axis.
MassFrictionPlant::Params seed000X() {
  MassFrictionPlant::Params p = MassFrictionPlant::defaults();
  p.mass = 0.45;
  p.viscous = 0.01;
  p.coulomb = 3.0;
  p.stat = 1.0;
  p.stribeck = 2.0;
  return p;
}

}  // namespace

TEST(MassFriction, DefaultsAreSeed000TableOneX) {
  const auto d = MassFrictionPlant::defaults(), x = seed000X();
  EXPECT_EQ(d.mass, x.mass);
  EXPECT_EQ(d.viscous, x.viscous);
  EXPECT_EQ(d.coulomb, x.coulomb);
  EXPECT_EQ(d.stat, x.stat);
  EXPECT_EQ(d.stribeck, x.stribeck);
}

TEST(MassFriction, OneNewtonOnOneKilogramIs1000MillimetresPerSecondSquared) {
  MassFrictionPlant::Params p = MassFrictionPlant::defaults();
  p.mass = 1.0;
  p.viscous = p.coulomb = p.stat = 0.0;
  MassFrictionPlant m(p, 1e-3);
  m.reset(0.0);
  for (int k = 1; k <= 500; ++k) {
    m.step(1.0, 0.0);
    const double t = k * 1e-3;
    EXPECT_LE(relErr(m.position(), 0.5 * 1000.0 * t * t), 1e-12);
    EXPECT_LE(relErr(m.velocity(), 1000.0 * t), 1e-12);
  }
  EXPECT_DOUBLE_EQ(m.inputForAcceleration(1000.0), 1.0);
}

TEST(MassFriction, StictionHoldsBelowBreakaway) {
  MassFrictionPlant m(seed000X(), 1e-3);
  EXPECT_DOUBLE_EQ(m.breakaway(), 4.0);
  m.reset(-1.25);
  for (int k = 0; k < 1000; ++k) m.step(k % 3 == 0 ? 3.999 : -3.999, 0.0);
  EXPECT_EQ(m.position(), -1.25);
  EXPECT_EQ(m.velocity(), 0.0);
  EXPECT_TRUE(m.stuck());
  // u - d is what counts: 3.5 N against a 0.6 N disturbance breaks away.
  m.step(3.5, -0.6);
  EXPECT_GT(m.velocity(), 0.0);
  EXPECT_GT(m.position(), -1.25);
}

TEST(MassFriction, BreaksAwayJustAboveAndMovesAsTheLawSays) {
  // From rest with F = 4.05 N > f_c + f_s the motion must follow
  // v' = 1000 (F - B v - f_c - f_s e^{-alpha v}) / m; an independent RK4 with
  // h = 0.1 us (error below 1e-15) is the reference. The plant's RK4 sub-steps keep
  // lambda h <= 0.1 for the Stribeck rate lambda = 1000 alpha f_s / m = 4.4e3 1/s
  // (h = 12.5 us, lambda h = 0.056), which leaves ~7e-8 relative through the
  // breakaway: 1e-7 bounds it, while a wrong term of the law would be off by > 1e-3.
  MassFrictionPlant m(seed000X(), 1e-3);
  m.reset(0.0);
  const double F = 4.05;
  double x = 0, v = 0;
  auto a = [&](double vv) { return 1000.0 * (F - 0.01 * vv - 3.0 - std::exp(-2.0 * vv)) / 0.45; };
  for (int k = 0; k < 60; ++k) {
    m.step(F, 0.0);
    const double h = 1e-7;
    for (int i = 0; i < 10000; ++i) {
      const double k1 = a(v), k2 = a(v + 0.5 * h * k1), k3 = a(v + 0.5 * h * k2), k4 = a(v + h * k3);
      x += h * v + h * h * (k1 + k2 + k3) / 6;
      v += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6;
    }
    ASSERT_FALSE(m.stuck());
    ASSERT_NEAR(m.velocity(), v, 1e-7 * std::max(1.0, v)) << k;
    ASSERT_NEAR(m.position(), x, 1e-7 * std::max(1.0, x)) << k;
  }
  // Friction falls from f_c + f_s at rest towards f_c (Stribeck), then rises with B v.
  EXPECT_DOUBLE_EQ(m.friction(0.0, +1), 4.0);
  EXPECT_NEAR(m.friction(1.0, +1), 3.0 + 0.01 + std::exp(-2.0), 1e-15);
  EXPECT_NEAR(m.friction(-1.0, -1), -m.friction(1.0, +1), 1e-15);
  EXPECT_LT(m.friction(2.0, +1), m.friction(0.5, +1));
}

TEST(MassFriction, SteadyVelocityFollowsTheStribeckCurve) {
  // With B = 1, f_c = 1, f_s = 1, alpha = 0.5 the friction v + 1 + e^{-v/2} rises
  // monotonically, so a constant force F > 2 settles at the unique v with
  // F = v + 1 + e^{-v/2}.
  MassFrictionPlant::Params p = seed000X();
  p.viscous = 1.0;
  p.coulomb = 1.0;
  p.stat = 1.0;
  p.stribeck = 0.5;
  for (double F : {2.05, 2.3, 3.0, 6.0}) {
    MassFrictionPlant m(p, 1e-3);
    m.reset(0.0);
    for (int k = 0; k < 3000; ++k) m.step(F, 0.0);
    double lo = 0, hi = F;  // bisection on the steady-state equation
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (mid + 1 + std::exp(-0.5 * mid) < F ? lo : hi) = mid;
    }
    EXPECT_LE(relErr(m.velocity(), lo), 1e-9) << F;
  }
}

TEST(MassFriction, EnergyNeverIncreasesWithoutInput) {
  for (double v0push : {8.0, 30.0}) {
    MassFrictionPlant m(seed000X(), 1e-3);
    m.reset(0.0);
    for (int k = 0; k < 40; ++k) m.step(v0push, 0.0);
    ASSERT_GT(m.velocity(), 1.0);
    double energy = 0.5 * 0.45 * m.velocity() * m.velocity();
    int k = 0;
    for (; k < 2000 && !m.stuck(); ++k) {
      m.step(0.0, 0.0);
      const double e = 0.5 * 0.45 * m.velocity() * m.velocity();
      ASSERT_LE(e, energy) << k;
      ASSERT_GE(m.velocity(), 0.0) << k;  // friction stops it, never reverses it
      energy = e;
    }
    ASSERT_TRUE(m.stuck());
    const double x = m.position();
    for (int j = 0; j < 100; ++j) m.step(0.0, 0.0);
    EXPECT_EQ(m.position(), x);
    EXPECT_EQ(m.velocity(), 0.0);
  }
}

TEST(MassFriction, ReversesWhenTheForceExceedsBreakawayTheOtherWay) {
  MassFrictionPlant m(seed000X(), 1e-3);
  m.reset(0.0);
  for (int k = 0; k < 30; ++k) m.step(6.0, 0.0);
  ASSERT_GT(m.velocity(), 0.0);
  int k = 0;
  while (m.velocity() > 0 && k++ < 1000) m.step(-6.0, 0.0);
  EXPECT_LT(m.velocity(), 0.0);  // passed through zero without sticking
  EXPECT_FALSE(m.stuck());
  EXPECT_DOUBLE_EQ(m.steadyInputForVelocity(45.0), 0.45);
}
