// Type-1 feed drive: exact ZOH against closed forms, seed 001 eq 2, friction.
#include <gtest/gtest.h>

#include <cmath>

#include "plant/type1_plant.h"
#include "plant_test_util.h"

using namespace cl;
using cl::test::relErr;

namespace {

Type1Plant::Params basic(double tau, double K) {
  Type1Plant::Params p = Type1Plant::defaults();
  p.tau = tau;
  p.gain = K;
  return p;
}

// Fine RK4 of tau_c c' + c = u, tau v' + v = K (c - d), x' = v for a held u.
struct Rk4Type1 {
  double tau, K, tauC;
  double x = 0, v = 0, c = 0;
  void run(double u, double d, double T, int n) {
    const double h = T / n;
    auto f = [&](double cv, double vv, double& dc, double& dv) {
      dc = (u - cv) / tauC;
      dv = (K * (cv - d) - vv) / tau;
    };
    for (int i = 0; i < n; ++i) {
      double c1, v1, c2, v2, c3, v3, c4, v4;
      f(c, v, c1, v1);
      f(c + 0.5 * h * c1, v + 0.5 * h * v1, c2, v2);
      f(c + 0.5 * h * c2, v + 0.5 * h * v2, c3, v3);
      f(c + h * c3, v + h * v3, c4, v4);
      x += h * (v + (h / 6) * (v1 + v2 + v3));
      c += h / 6 * (c1 + 2 * c2 + 2 * c3 + c4);
      v += h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
    }
  }
};

}  // namespace

TEST(Type1, StepResponseIsTheAnalyticOne) {
  // K/(s(tau s + 1)) with a step U: x = K U (t - tau (1 - e^{-t/tau})), v = K U (1 - e^{-t/tau}).
  const double tau = 0.045, K = 10.0, U = 0.7, T = 1e-3;
  Type1Plant p(basic(tau, K), T);
  p.reset(0.0);
  for (int k = 1; k <= 3000; ++k) {
    p.step(U, 0.0);
    const double t = k * T;
    EXPECT_LE(relErr(p.position(), K * U * (t - tau * (1 - std::exp(-t / tau)))), 1e-9) << k;
    EXPECT_LE(relErr(p.velocity(), K * U * (1 - std::exp(-t / tau))), 1e-9) << k;
  }
}

TEST(Type1, SampledRampResponseIsTheSumOfShiftedSteps) {
  // u_k = r k T held: steps of r T at t = T, 2T, ... The response at t_n is
  // r T sum_{j=1}^{n-1} s(j T) with s(t) = K (t - tau + tau e^{-t/tau}); in closed form
  // K r T (T n(n-1)/2 - (n-1) tau + tau q (1 - q^{n-1}) / (1 - q)), q = e^{-T/tau}.
  const double tau = 0.065, K = 11.5, r = 0.8, T = 1e-3, x0 = 3.0;
  Type1Plant p(basic(tau, K), T);
  p.reset(x0);
  const double q = std::exp(-T / tau);
  for (int n = 1; n <= 2000; ++n) {
    p.step(r * (n - 1) * T, 0.0);
    if (n < 2) continue;
    const double m = n - 1.0;
    const double want = K * r * T * (T * n * m / 2 - m * tau + tau * q * (1 - std::pow(q, m)) / (1 - q));
    EXPECT_LE(relErr(p.position() - x0, want), 1e-9) << n;
  }
}

TEST(Type1, CurrentLagStepIsAnalyticAndMatchesRk4) {
  // With the lag: x = K U (t - (tau + tau_c) + (tau^2 e^{-t/tau} - tau_c^2 e^{-t/tau_c}) / (tau - tau_c)).
  const double tau = 0.045, K = 10.0, tc = 0.004, U = 0.5, T = 1e-3;
  Type1Plant::Params prm = basic(tau, K);
  prm.currentLag = tc;
  Type1Plant p(prm, T);
  p.reset(0.0);
  for (int k = 1; k <= 1000; ++k) {
    p.step(U, 0.0);
    const double t = k * T;
    const double want =
        K * U * (t - (tau + tc) + (tau * tau * std::exp(-t / tau) - tc * tc * std::exp(-t / tc)) / (tau - tc));
    EXPECT_LE(relErr(p.position(), want), 1e-9) << k;
  }
  // A varying staircase input with a disturbance against a fine RK4 (h = 1 us: its
  // error ~ (h / tau_c)^4 ~ 1e-14 is far below the tolerance).
  Type1Plant q(prm, T);
  q.reset(0.0);
  Rk4Type1 ref{tau, K, tc};
  for (int k = 0; k < 600; ++k) {
    const double u = std::sin(0.02 * k) + 0.3 * std::cos(0.11 * k), d = 0.1;
    q.step(u, d);
    ref.run(u, d, T, 1000);
    ASSERT_NEAR(q.position(), ref.x, 1e-9 * std::max(1.0, std::abs(ref.x))) << k;
    ASSERT_NEAR(q.velocity(), ref.v, 1e-9 * std::max(1.0, std::abs(ref.v))) << k;
    ASSERT_NEAR(q.laggedInput(), ref.c, 1e-12) << k;
  }
}

TEST(Type1, Seed001Eq2FollowingErrorIsFeedOverVelocityGain) {
  // A P-controlled type-1 axis following a ramp at feed f settles to e = f / (kp K)
  // (seed 001 eq 2, K_v = kp K), for both axes of seed 001 Table 2.
  struct Axis { double tau, K; };
  for (Axis a : {Axis{0.045, 10.0}, Axis{0.065, 11.5}}) {
    const double kp = 5.0, f = 62.0, T = 1e-3;
    Type1Plant p(basic(a.tau, a.K), T);
    p.reset(0.0);
    double e = 0;
    for (int k = 0; k < 4000; ++k) {
      e = f * k * T - p.position();
      p.step(kp * e, 0.0);
    }
    const double want = f / (kp * a.K);
    EXPECT_LE(relErr(e, want), 1e-3) << "tau " << a.tau;
  }
}

TEST(Type1, StictionHoldsBelowBreakawayWithAndWithoutLag) {
  for (double lag : {0.0, 0.003}) {
    Type1Plant::Params prm = basic(0.045, 10.0);
    prm.coulomb = 0.2;
    prm.stat = 0.1;
    prm.currentLag = lag;
    Type1Plant p(prm, 1e-3);
    p.reset(2.5);
    for (int k = 0; k < 500; ++k) p.step(k % 2 ? 0.299 : -0.299, 0.0);
    EXPECT_EQ(p.position(), 2.5);
    EXPECT_EQ(p.velocity(), 0.0);
    EXPECT_TRUE(p.stuck());
    // The disturbance counts: u - d beyond breakaway moves the axis, backwards here.
    p.step(0.0, 0.31);
    for (int k = 0; k < 20; ++k) p.step(0.0, 0.31);
    EXPECT_LT(p.position(), 2.5);
    EXPECT_LT(p.velocity(), 0.0);
  }
}

TEST(Type1, CoulombAndViscousGiveTheSteadyVelocity) {
  // tau v' + v = K (u - coulomb - viscous v)  =>  v_ss = K (u - coulomb) / (1 + K viscous).
  Type1Plant::Params prm = basic(0.045, 10.0);
  prm.coulomb = 0.2;
  prm.viscous = 0.01;
  Type1Plant p(prm, 1e-3);
  p.reset(0.0);
  for (int k = 0; k < 3000; ++k) p.step(1.5, 0.0);
  EXPECT_LE(relErr(p.velocity(), 10.0 * 1.3 / 1.1), 1e-12);
  EXPECT_DOUBLE_EQ(p.steadyInputForVelocity(50.0), 1.1 * 50.0 / 10.0);
  EXPECT_DOUBLE_EQ(p.inputForAcceleration(100.0), 0.045 * 100.0 / 10.0);
}

TEST(Type1, StopsWithoutChatterUnderPositionControl) {
  // P control towards a target: the underdamped loop swings a few times (half period
  // ~ 48 ms), then the axis sticks for good with |kp e| <= breakaway and a velocity of
  // exactly zero. Chatter would show as sign flips a sample or two apart.
  for (double lag : {0.0, 0.002}) {
    Type1Plant::Params prm = basic(0.045, 10.0);
    prm.coulomb = 0.2;
    prm.stat = 0.05;
    prm.currentLag = lag;
    Type1Plant p(prm, 1e-3);
    p.reset(0.0);
    const double kp = 20.0, target = 1.0;
    int lastSign = 0, lastFlip = -1000, minGap = 1000, stuckAt = -1;
    for (int k = 0; k < 3000; ++k) {
      p.step(kp * (target - p.position()), 0.0);
      const int s = (p.velocity() > 0) - (p.velocity() < 0);
      if (s != lastSign) {
        minGap = std::min(minGap, k - lastFlip);
        lastFlip = k;
      }
      lastSign = s;
      if (p.stuck() && stuckAt < 0) stuckAt = k;
      if (stuckAt >= 0) {
        ASSERT_TRUE(p.stuck()) << "broke loose again at k = " << k;
      }
    }
    ASSERT_GE(stuckAt, 0);
    EXPECT_LT(stuckAt, 1000) << "lag " << lag;
    EXPECT_GE(minGap, 20) << "lag " << lag;
    EXPECT_EQ(p.velocity(), 0.0);
    EXPECT_LE(std::abs(kp * (target - p.position())), 0.25 + 1e-12);
  }
}

TEST(Type1, SaturationLimitsTheInput) {
  Type1Plant::Params prm = basic(0.045, 10.0);
  prm.saturation = 2.0;
  Type1Plant p(prm, 1e-3), q(basic(0.045, 10.0), 1e-3);
  EXPECT_EQ(p.inputLimit(), 2.0);
  EXPECT_TRUE(std::isinf(q.inputLimit()));
  p.reset(0);
  q.reset(0);
  for (int k = 0; k < 100; ++k) {
    p.step(50.0, 0.0);
    q.step(2.0, 0.0);
  }
  EXPECT_EQ(p.position(), q.position());
}
