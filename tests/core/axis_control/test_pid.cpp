// P / PD / PID: discretisation, integral action, derivative filter, anti-windup,
// feed-forward.
#include <gtest/gtest.h>

#include <cmath>

#include "control/pid.h"
#include "plant/type1_plant.h"

using namespace cl;

namespace {

PidController make(const ModelDesc& desc, double kp, double ki, double kd, double filter = 0,
                   double T = 1e-3) {
  PidController::Gains g;
  g.kp = kp;
  g.ki = ki;
  g.kd = kd;
  g.filter = filter;
  return PidController(desc, g, AxisControllerContext{T, 0, 0});
}

}  // namespace

TEST(Pid, POnlyIsExactlyKpTimesError) {
  for (const ModelDesc* d : {&pControllerDesc(), &pidControllerDesc()}) {
    PidController c = make(*d, 5.0, 0.0, 0.0);
    c.setOutputLimit(1.0);  // the limit must not clip a P controller's output
    for (int k = 0; k < 1000; ++k) {
      const double e = std::sin(0.37 * k) * std::pow(10.0, (k % 7) - 3);
      EXPECT_EQ(c.update({e, 100.0, 1e4}), 5.0 * e);
    }
    EXPECT_EQ(c.type(), d->type);
  }
}

TEST(Pid, IntegralIsTheBackwardRectangleSum) {
  PidController c = make(pidControllerDesc(), 2.0, 50.0, 0.0);
  double sum = 0;
  for (int k = 0; k < 200; ++k) {
    const double e = 0.01 * std::cos(0.1 * k);
    sum += e;
    EXPECT_NEAR(c.update({e, 0, 0}), 2.0 * e + 50.0 * 1e-3 * sum, 1e-15);
  }
}

TEST(Pid, IntegralRemovesTheSteadyErrorOfAConstantDisturbance) {
  // Type-1 axis at rest under a constant load d: with P only the axis holds e = d / kp
  // (seed 001 eq 6 for one axis); the integral drives the error to zero.
  for (double ki : {0.0, 20.0}) {
    Type1Plant p(Type1Plant::defaults(), 1e-3);
    PidController c = make(pidControllerDesc(), 5.0, ki, 0.0);
    p.reset(0.0);
    double e = 0;
    for (int k = 0; k < 8000; ++k) {
      e = 0.0 - p.position();
      p.step(c.update({e, 0, 0}), 0.4);
    }
    if (ki == 0) {
      EXPECT_NEAR(e, 0.4 / 5.0, 1e-9);
    } else {
      EXPECT_NEAR(e, 0.0, 1e-9);
      EXPECT_NEAR(c.integralTerm(), 0.4, 1e-8);
    }
  }
}

TEST(Pid, DerivativeIsTheFilteredBackwardDifference) {
  // Error ramp e_k = r k T: the unfiltered D term is kd r from the second sample on;
  // with the filter it is kd r (1 - a^k), a = T_f / (T_f + T) (backward Euler of
  // kd s / (T_f s + 1)); the first sample has no derivative kick.
  const double kd = 0.1, r = 3.0, T = 1e-3, Tf = 0.005;
  PidController raw = make(pdControllerDesc(), 0.0, 0.0, kd);
  PidController filt = make(pdControllerDesc(), 0.0, 0.0, kd, Tf);
  const double a = Tf / (Tf + T);
  for (int k = 0; k < 100; ++k) {
    const double e = 7.0 + r * k * T;  // offset: no kick from the initial error
    const double ur = raw.update({e, 0, 0}), uf = filt.update({e, 0, 0});
    if (k == 0) {
      EXPECT_EQ(ur, 0.0);
      EXPECT_EQ(uf, 0.0);
      continue;
    }
    EXPECT_NEAR(ur, kd * r, 1e-9);
    EXPECT_NEAR(uf, kd * r * (1 - std::pow(a, k)), 1e-9) << k;
  }
  // A noisy error: the filter cuts the D term's jitter.
  PidController raw2 = make(pdControllerDesc(), 0.0, 0.0, kd), filt2 = make(pdControllerDesc(), 0.0, 0.0, kd, Tf);
  double sr = 0, sf = 0;
  for (int k = 0; k < 1000; ++k) {
    const double e = 1e-4 * ((k * 7919) % 13 - 6);
    const double ur = raw2.update({e, 0, 0}), uf = filt2.update({e, 0, 0});
    sr += ur * ur;
    sf += uf * uf;
  }
  EXPECT_LT(sf, 0.1 * sr);
}

TEST(Pid, AntiWindupRecoversQuicklyAfterSaturation) {
  // A saturated type-1 axis (|u| <= 0.5) commanded 20 mm: without anti-windup the
  // integral winds up during the long saturated move and the axis overshoots badly.
  auto run = [](bool antiWindup) {
    Type1Plant::Params prm = Type1Plant::defaults();
    prm.saturation = 0.5;
    Type1Plant p(prm, 1e-3);
    PidController c = make(pidControllerDesc(), 5.0, 20.0, 0.0);
    if (antiWindup) c.setOutputLimit(p.inputLimit());
    p.reset(0.0);
    double overshoot = 0;
    int settled = -1;
    for (int k = 0; k < 20000; ++k) {
      const double e = 20.0 - p.position();
      p.step(c.update({e, 0, 0}), 0.0);
      overshoot = std::max(overshoot, p.position() - 20.0);
      if (std::abs(e) > 0.01) {
        settled = -1;
      } else if (settled < 0) {
        settled = k;
      }
    }
    return std::pair(overshoot, settled);
  };
  const auto [osOn, tOn] = run(true);
  const auto [osOff, tOff] = run(false);
  ASSERT_GE(tOn, 0);
  // The saturated move itself takes 20 mm / (K 0.5 = 5 mm/s) = 4 s.
  EXPECT_LT(osOn, 0.25);
  EXPECT_GT(osOff, 10 * osOn);
  EXPECT_LT(tOn, 5500);
  EXPECT_TRUE(tOff < 0 || tOff > tOn + 1000);
}

TEST(Pid, IntegralLimitCapsTheIntegralTerm) {
  PidController::Gains g;
  g.kp = 1;
  g.ki = 100;
  g.integralLimit = 0.3;
  PidController c(pidControllerDesc(), g, AxisControllerContext{1e-3, 0, 0});
  for (int k = 0; k < 1000; ++k) c.update({1.0, 0, 0});
  EXPECT_EQ(c.integralTerm(), 0.3);
  EXPECT_EQ(c.update({1.0, 0, 0}), 1.3);
  c.reset();
  EXPECT_EQ(c.integralTerm(), 0.0);
}

TEST(Pid, VelocityFeedForwardRemovesTheFollowingError) {
  // Type-1 axis on a ramp: P alone lags by f / (kp K) (seed 001 eq 2); adding the full
  // velocity feed-forward u_ff = f / K (steadyInputForVelocity) removes that lag.
  const double f = 62.0, T = 1e-3;
  Type1Plant p(Type1Plant::defaults(), T);
  PidController::Gains g;
  g.kp = 5.0;
  g.velocityFf = 1.0;
  PidController c(pidControllerDesc(), g, AxisControllerContext{T, p.steadyInputForVelocity(1.0), 0});
  p.reset(0.0);
  double e = 0;
  for (int k = 0; k < 5000; ++k) {
    e = f * k * T - p.position();
    p.step(c.update({e, f, 0}), 0.0);
  }
  // What remains is the half-sample offset of a ZOH input against the sampled ramp:
  // x lags the continuous ramp by the exact discrete steady state, far below f / (kp K) = 1.24 mm.
  EXPECT_LT(std::abs(e), 0.002 * f / (5.0 * 10.0));
}

TEST(Pid, AccelerationFeedForwardUsesTheContextGain) {
  PidController::Gains g;
  g.kp = 0;
  g.accelFf = 0.5;
  g.velocityFf = 0.25;
  PidController c(pdControllerDesc(), g, AxisControllerContext{1e-3, 0.1, 0.0045});
  EXPECT_DOUBLE_EQ(c.update({0.0, 40.0, 200.0}), 0.25 * 0.1 * 40.0 + 0.5 * 0.0045 * 200.0);
}
