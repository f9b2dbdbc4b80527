// Results must not depend on the sampling time T: the same continuous-time input
// (here piecewise constant on 1 ms blocks, so that every T sees exactly the same
// input signal) must give the same motion at common times, with friction on so that
// stick, breakaway and reversals happen inside periods.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

#include "plant/mass_friction_plant.h"
#include "plant/type1_plant.h"

using namespace cl;

namespace {

struct Trace {
  std::vector<double> x, v;
  int stuckSamples = 0, reversals = 0;
};

// Runs `seconds` of input(t_block) with period T = 1 ms / per, sampling every 1 ms.
Trace run(AxisPlant& p, const std::function<bool()>& stuck, int per, double seconds,
          const std::function<double(double)>& input) {
  const double block = 1e-3;
  Trace tr;
  p.reset(0.0);
  int lastSign = 0;
  const int blocks = static_cast<int>(std::lround(seconds / block));
  for (int b = 0; b < blocks; ++b) {
    const double u = input(b * block);
    for (int i = 0; i < per; ++i) p.step(u, 0.0);
    tr.x.push_back(p.position());
    tr.v.push_back(p.velocity());
    if (stuck()) ++tr.stuckSamples;
    const int s = (p.velocity() > 0) - (p.velocity() < 0);
    if (s != 0 && lastSign != 0 && s != lastSign) ++tr.reversals;
    if (s != 0) lastSign = s;
  }
  return tr;
}

double maxDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

Type1Plant::Params type1WithFriction() {
  Type1Plant::Params p = Type1Plant::defaults();
  p.coulomb = 0.2;
  p.stat = 0.05;
  p.viscous = 0.002;
  p.currentLag = 0.003;
  return p;
}

double type1Input(double t) { return 0.5 * std::sin(2 * std::numbers::pi * 1.5 * t) + 0.12 * std::sin(2 * std::numbers::pi * 9 * t); }
double massInput(double t) { return 6.0 * std::sin(2 * std::numbers::pi * 2 * t) + 0.5; }

}  // namespace

// Tolerance: type-1 motion is computed from exact exponentials, with zero crossings
// and breakaways located to 1e-15 of a sub-step, so two T differ only by rounding
// (~1e-16 relative per operation over a few thousand operations on motions of a few
// mm; measured 1e-14 mm). 1e-12 mm and 1e-11 mm/s keep a margin while any O(T) or
// O(h) integration error (>= 1e-6 here) would fail by orders of magnitude.
TEST(TIndependence, Type1WithFrictionAndLag) {
  for (int per : {4, 3}) {  // 0.25 ms (sub-step grids coincide) and 1/3 ms (they do not)
    Type1Plant a(type1WithFriction(), 1e-3), b(type1WithFriction(), 1e-3 / per);
    Trace ta = run(a, [&] { return a.stuck(); }, 1, 2.0, type1Input);
    Trace tb = run(b, [&] { return b.stuck(); }, per, 2.0, type1Input);
    ASSERT_GT(ta.stuckSamples, 50);  // the run really sticks and reverses
    ASSERT_GE(ta.reversals, 4);
    EXPECT_LT(maxDiff(ta.x, tb.x), 1e-12) << "T = 1 ms / " << per;
    EXPECT_LT(maxDiff(ta.v, tb.v), 1e-11) << "T = 1 ms / " << per;
  }
}

// Tolerance for the mass: its nonlinear friction is integrated by RK4 on a fixed
// sub-step grid (12.5 us; at T = 1/3 ms it is 12.35 us instead), and a period where
// the Stribeck term is below rounding is one exact linear step. Two T therefore
// differ by RK4's error wherever one run sub-steps and the other does not, or the
// grids differ: ~(lambda h)^5 / 120 per step with lambda = 1000 alpha f_s
// e^{-alpha |v|} / m <= 4.4e3 1/s, lambda h <= 0.056, only in the short spans near
// standstill (measured: 1e-11 mm with coinciding grids, 2e-10 mm and 5e-9 mm/s with
// different ones). 1e-9 mm and 2e-8 mm/s bound that; an O(T) error (a stick or
// reversal decided a period late: ~1e-3 mm here) would fail by six orders.
TEST(TIndependence, MassFrictionSeed000) {
  MassFrictionPlant::Params prm = MassFrictionPlant::defaults();
  struct Case { int per; double tolX, tolV; };
  for (Case c : {Case{4, 1e-9, 2e-8}, Case{3, 1e-9, 2e-8}}) {
    MassFrictionPlant a(prm, 1e-3), b(prm, 1e-3 / c.per);
    Trace ta = run(a, [&] { return a.stuck(); }, 1, 2.0, massInput);
    Trace tb = run(b, [&] { return b.stuck(); }, c.per, 2.0, massInput);
    ASSERT_GT(ta.stuckSamples, 50);
    ASSERT_GE(ta.reversals, 4);
    EXPECT_LT(maxDiff(ta.x, tb.x), c.tolX) << "T = 1 ms / " << c.per;
    EXPECT_LT(maxDiff(ta.v, tb.v), c.tolV) << "T = 1 ms / " << c.per;
  }
}
