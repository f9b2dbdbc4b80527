// Friction plants against an independent brute-force integration: RK4 at h = 0.1 us
// with the stick / slip rule applied at every tiny step. The reference places each
// event only to within h, an O(h) error that shows as ~1e-8 mm and ~4e-7 mm/s
// (measured 2.3e-8 mm, 3.9e-7 mm/s for type 1; 4e-9 mm, 1e-7 mm/s for the mass):
// hence the tolerances 1e-7 mm and 2e-6 mm/s. A plant that decided stick or reversal
// only at sample instants would be off by ~1e-3 mm.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plant/mass_friction_plant.h"
#include "plant/type1_plant.h"

using namespace cl;

namespace {

// Brute force for tau_c c' + c = u, tau v' + v = K (c - d - coulomb sgn v - b v).
struct Type1Ref {
  Type1Plant::Params p;
  double x = 0, v = 0, c = 0;
  int dir = 0;
  void period(double u, double T) {
    const double h = 1e-7, brk = p.coulomb + p.stat;
    const int n = static_cast<int>(std::lround(T / h));
    for (int i = 0; i < n; ++i) {
      const double dc = (u - c) / p.currentLag;
      if (dir == 0) {
        c += h * dc;  // first order is enough while stuck: c is smooth
        if (std::abs(c) > brk) dir = c > 0 ? 1 : -1;
        continue;
      }
      auto f = [&](double cc, double vv, double& oc, double& ov) {
        oc = (u - cc) / p.currentLag;
        ov = (p.gain * (cc - p.coulomb * dir - p.viscous * vv) - vv) / p.tau;
      };
      double c1, v1, c2, v2, c3, v3, c4, v4;
      f(c, v, c1, v1);
      f(c + 0.5 * h * c1, v + 0.5 * h * v1, c2, v2);
      f(c + 0.5 * h * c2, v + 0.5 * h * v2, c3, v3);
      f(c + h * c3, v + h * v3, c4, v4);
      const double vn = v + h / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
      x += h * (v + h / 6 * (v1 + v2 + v3));
      c += h / 6 * (c1 + 2 * c2 + 2 * c3 + c4);
      v = vn;
      if (v * dir <= 0) {
        v = 0;
        dir = std::abs(c) <= brk ? 0 : (c > 0 ? 1 : -1);
      }
    }
  }
};

// Brute force for m v' = 1000 (F - B v - (f_c + f_s e^{-alpha |v|}) sgn v).
struct MassRef {
  MassFrictionPlant::Params p;
  double x = 0, v = 0;
  int dir = 0;
  void period(double F, double T) {
    const double h = 1e-7, brk = p.coulomb + p.stat;
    const int n = static_cast<int>(std::lround(T / h));
    auto a = [&](double vv) {
      return 1000.0 / p.mass *
             (F - p.viscous * vv - dir * (p.coulomb + p.stat * std::exp(-p.stribeck * dir * vv)));
    };
    for (int i = 0; i < n; ++i) {
      if (dir == 0) {
        if (std::abs(F) <= brk) return;
        dir = F > 0 ? 1 : -1;
      }
      const double k1 = a(v), k2 = a(v + 0.5 * h * k1), k3 = a(v + 0.5 * h * k2), k4 = a(v + h * k3);
      x += h * v + h * h * (k1 + k2 + k3) / 6;
      v += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6;
      if (v * dir <= 0) {
        v = 0;
        dir = std::abs(F) <= brk ? 0 : (F > 0 ? 1 : -1);
      }
    }
  }
};

}  // namespace

TEST(FrictionReference, Type1WithLagStickAndReversal) {
  Type1Plant::Params prm = Type1Plant::defaults();
  prm.coulomb = 0.2;
  prm.stat = 0.05;
  prm.viscous = 0.002;
  prm.currentLag = 0.003;
  Type1Plant plant(prm, 1e-3);
  plant.reset(0.0);
  Type1Ref ref{prm};
  int stuck = 0, reversals = 0, last = 0;
  for (int k = 0; k < 700; ++k) {
    const double t = k * 1e-3;
    const double u = 0.5 * std::sin(2 * std::numbers::pi * 1.5 * t) + 0.12 * std::sin(2 * std::numbers::pi * 9 * t);
    plant.step(u, 0.0);
    ref.period(u, 1e-3);
    ASSERT_NEAR(plant.position(), ref.x, 1e-7) << k;
    ASSERT_NEAR(plant.velocity(), ref.v, 2e-6) << k;
    stuck += plant.stuck();
    const int s = (plant.velocity() > 0) - (plant.velocity() < 0);
    if (s && last && s != last) ++reversals;
    if (s) last = s;
  }
  EXPECT_GT(stuck, 20);
  EXPECT_GE(reversals, 1);
}

TEST(FrictionReference, MassFrictionSeed000StickAndReversal) {
  const MassFrictionPlant::Params prm = MassFrictionPlant::defaults();
  MassFrictionPlant plant(prm, 1e-3);
  plant.reset(0.0);
  MassRef ref{prm};
  int stuck = 0, reversals = 0, last = 0;
  for (int k = 0; k < 700; ++k) {
    const double F = 6.0 * std::sin(2 * std::numbers::pi * 2 * k * 1e-3) + 0.5;
    plant.step(F, 0.0);
    ref.period(F, 1e-3);
    ASSERT_NEAR(plant.position(), ref.x, 1e-7) << k;
    ASSERT_NEAR(plant.velocity(), ref.v, 2e-6) << k;
    stuck += plant.stuck();
    const int s = (plant.velocity() > 0) - (plant.velocity() < 0);
    if (s && last && s != last) ++reversals;
    if (s) last = s;
  }
  EXPECT_GT(stuck, 20);
  EXPECT_GE(reversals, 1);
}
