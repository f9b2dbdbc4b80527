// Second-order (J, B, Kt) drive with a lead screw: exact ZOH and units.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plant/second_order_plant.h"
#include "plant_test_util.h"

using namespace cl;
using cl::test::relErr;

TEST(SecondOrder, StepResponseIsTheAnalyticOne) {
  // x'' = a (u - d) - beta x', a = p Kt / (2 pi J), beta = B / J; from rest with a
  // step U: x = (a U / beta) (t - (1 - e^{-beta t}) / beta).
  SecondOrderPlant::Params p = SecondOrderPlant::defaults();
  SecondOrderPlant s(p, 1e-3);
  const double a = p.pitch * p.torqueConstant / (2 * std::numbers::pi * p.inertia);
  const double beta = p.damping / p.inertia;
  EXPECT_DOUBLE_EQ(s.accelPerInput(), a);
  EXPECT_DOUBLE_EQ(s.dampingRate(), beta);
  s.reset(1.0);
  const double U = 0.3, D = 0.1;
  for (int k = 1; k <= 1000; ++k) {
    s.step(U, D);
    const double t = k * 1e-3;
    const double want = a * (U - D) / beta * (t - (1 - std::exp(-beta * t)) / beta);
    EXPECT_LE(relErr(s.position() - 1.0, want), 1e-9) << k;
    EXPECT_LE(relErr(s.velocity(), a * (U - D) / beta * (1 - std::exp(-beta * t))), 1e-9) << k;
  }
}

TEST(SecondOrder, LeadScrewUnits) {
  // Undamped: one second of 1 N*m on J = 1 kg*m^2 turns the motor by 1/2 rad, so the
  // table travels pitch / (2 pi) / 2 mm.
  SecondOrderPlant::Params p = SecondOrderPlant::defaults();
  p.inertia = 1.0;
  p.damping = 0.0;
  p.torqueConstant = 1.0;
  p.pitch = 10.0;
  SecondOrderPlant s(p, 1e-3);
  s.reset(0.0);
  for (int k = 0; k < 1000; ++k) s.step(1.0, 0.0);
  EXPECT_LE(relErr(s.position(), 10.0 / (2 * std::numbers::pi) / 2), 1e-12);
}

TEST(SecondOrder, SteadyInputHoldsTheVelocity) {
  SecondOrderPlant s(SecondOrderPlant::defaults(), 1e-3);
  s.reset(0.0);
  const double v = 40.0, u = s.steadyInputForVelocity(v);
  // B v / Kt with v converted to motor speed: 2 pi v / p rad/s.
  EXPECT_LE(relErr(u, 0.14 * (2 * std::numbers::pi * v / 5.0) / 2.5), 1e-12);
  for (int k = 0; k < 5000; ++k) s.step(u, 0.0);
  EXPECT_LE(relErr(s.velocity(), v), 1e-12);
}
