// Backlash, encoder quantisation and measurement noise around a plant.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plant/imperfections.h"
#include "plant/mass_friction_plant.h"
#include "plant/type1_plant.h"
#include "plant_test_util.h"

using namespace cl;

namespace {

// A drive that goes exactly where it is told: step(x, v) puts it at x with
// velocity v, so backlash can be checked against exact geometry.
class Kinematic final : public AxisPlant {
 public:
  std::string_view type() const override { return "kinematic"; }
  void reset(double x0) override { x_ = x0, v_ = 0; }
  void step(double u, double d) override { x_ = u, v_ = d; }
  double position() const override { return x_; }
  double velocity() const override { return v_; }
  double steadyInputForVelocity(double) const override { return 0; }

 private:
  double x_ = 0, v_ = 0;
};

ParamValues imp(double backlash, double resolution, double noise, double seed = 1) {
  ParamValues v = defaultValues(imperfectionsDesc());
  v.set("backlash_mm", backlash);
  v.set("resolution_mm", resolution);
  v.set("noise_mm", noise);
  v.set("noise_seed", seed);
  return v;
}

}  // namespace

TEST(Imperfections, ZeroValuesAreBitIdenticalToTheBarePlant) {
  auto fric = Type1Plant::defaults();
  fric.coulomb = 0.2;
  fric.currentLag = 0.002;
  Type1Plant bare(fric, 1e-3);
  ImperfectPlant wrapped(std::make_unique<Type1Plant>(fric, 1e-3), defaultValues(imperfectionsDesc()), 1e-3);
  MassFrictionPlant bareM(MassFrictionPlant::defaults(), 1e-3);
  ImperfectPlant wrappedM(std::make_unique<MassFrictionPlant>(MassFrictionPlant::defaults(), 1e-3),
                          ParamValues{}, 1e-3);
  EXPECT_TRUE(wrapped.ideal());
  bare.reset(0.5);
  wrapped.reset(0.5);
  bareM.reset(0.5);
  wrappedM.reset(0.5);
  for (int k = 0; k < 3000; ++k) {
    const double u = std::sin(0.004 * k) + 0.05 * std::sin(0.3 * k);
    bare.step(u, 0.01);
    wrapped.step(u, 0.01);
    bareM.step(8 * u, 0.1);
    wrappedM.step(8 * u, 0.1);
    ASSERT_EQ(wrapped.position(), bare.position());
    ASSERT_EQ(wrapped.velocity(), bare.velocity());
    ASSERT_EQ(wrapped.measuredPosition(), bare.position());
    ASSERT_EQ(wrappedM.position(), bareM.position());
    ASSERT_EQ(wrappedM.measuredPosition(), bareM.position());
  }
}

TEST(Imperfections, BacklashTakesUpHalfTheGapFirstAndTheWholeGapAtEachReversal) {
  const double b = 0.02;
  ImperfectPlant p(std::make_unique<Kinematic>(), imp(b, 0, 0), 1e-3);
  p.reset(0.0);
  p.step(0.009, 1.0);  // inside the first half gap: the table stays
  EXPECT_EQ(p.position(), 0.0);
  EXPECT_EQ(p.velocity(), 0.0);
  p.step(0.5, 1.0);  // engaged: the table trails by b/2
  EXPECT_DOUBLE_EQ(p.position(), 0.5 - b / 2);
  EXPECT_EQ(p.velocity(), 1.0);
  p.step(0.5, 0.0);  // the drive stops at the contact
  EXPECT_EQ(p.velocity(), 0.0);
  // Reversal: the drive must travel back the whole gap before the table moves.
  p.step(0.5 - 0.019, -1.0);
  EXPECT_DOUBLE_EQ(p.position(), 0.49);
  EXPECT_EQ(p.velocity(), 0.0);
  p.step(0.3, -1.0);
  EXPECT_DOUBLE_EQ(p.position(), 0.3 + b / 2);
  EXPECT_EQ(p.velocity(), -1.0);
  // Lost motion over a full back-and-forth equals the gap.
  EXPECT_NEAR((0.5 - 0.3) - (0.49 - (0.3 + b / 2)), b, 1e-15);
}

TEST(Imperfections, ReversalInsideAPeriodIsResolved) {
  // Drive x = sin(w t) sampled so that the peak falls between two samples: the table
  // must still reach (peak - b/2) = 1 - b/2, which the samples alone would miss.
  const double b = 0.05, w = 2 * std::numbers::pi, T = 0.03;
  ImperfectPlant p(std::make_unique<Kinematic>(), imp(b, 0, 0), T);
  p.reset(0.0);
  double sampledMax = 0;
  for (int k = 1; k <= 9; ++k) {  // up to t = 0.27 s, just past the peak
    const double t = k * T;
    p.step(std::sin(w * t), w * std::cos(w * t));
    sampledMax = std::max(sampledMax, std::sin(w * t));
  }
  ASSERT_LT(sampledMax, 1 - 1e-3);  // peak at t = 0.25 s, samples at 0.24 and 0.27 s
  // The table stopped at the peak minus half the gap; the cubic through the two
  // samples errs by about (w T)^4 / 384 = 3e-6, the samples alone by 2e-3.
  EXPECT_NEAR(p.position(), 1 - b / 2, 1e-5);
  EXPECT_EQ(p.velocity(), 0.0);
}

TEST(Imperfections, EncoderQuantisesToWholeCounts) {
  const double r = 0.001;
  ImperfectPlant p(std::make_unique<Kinematic>(), imp(0, r, 0), 1e-3);
  p.reset(0.0);
  for (int k = 0; k < 2000; ++k) {
    const double x = 0.37e-3 * k - 0.2;
    p.step(x, 0.37);
    const double y = p.measuredPosition();
    EXPECT_EQ(p.position(), x);
    EXPECT_LE(std::abs(y - x), r / 2 + 1e-15) << k;
    EXPECT_NEAR(y / r, std::round(y / r), 1e-9) << k;
    EXPECT_EQ(y, r * std::round(x / r));
  }
}

TEST(Imperfections, NoiseIsSeededGaussianAndRepeatable) {
  const double sigma = 0.002;
  auto sample = [&](double seed, int n) {
    ImperfectPlant p(std::make_unique<Kinematic>(), imp(0, 0, sigma, seed), 1e-3);
    p.reset(1.0);
    std::vector<double> out;
    for (int k = 0; k < n; ++k) {
      p.step(1.0, 0.0);
      out.push_back(p.measuredPosition() - p.position());
      EXPECT_EQ(p.measuredPosition(), p.measuredPosition());  // constant within a sample
    }
    return out;
  };
  const int n = 20000;
  const auto a = sample(7, n), b = sample(7, n), c = sample(8, n);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double mean = 0, var = 0;
  for (double x : a) mean += x / n;
  for (double x : a) var += (x - mean) * (x - mean) / (n - 1);
  EXPECT_LT(std::abs(mean), 4 * sigma / std::sqrt(n));
  // The sample standard deviation of n normal draws has relative spread 1/sqrt(2n) = 0.5 %.
  EXPECT_NEAR(std::sqrt(var), sigma, 0.03 * sigma);
  // Gaussian shape, not only its sigma: 68.27 % of the draws within 1 sigma and 95.45 %
  // within 2 sigma (uniform noise of the same sigma gives 57.7 % and 100 %). A share
  // of n = 20000 draws has a standard error of at most 0.35 %; 1.5 % is over 4 of them.
  double in1 = 0, in2 = 0;
  for (double x : a) {
    in1 += std::abs(x) <= sigma ? 1.0 / n : 0.0;
    in2 += std::abs(x) <= 2 * sigma ? 1.0 / n : 0.0;
  }
  EXPECT_NEAR(in1, 0.6827, 0.015);
  EXPECT_NEAR(in2, 0.9545, 0.008);
  // Within one run, reset restarts the sequence.
  ImperfectPlant p(std::make_unique<Kinematic>(), imp(0, 0, sigma, 7), 1e-3);
  p.reset(1.0);
  p.step(1.0, 0.0);
  const double first = p.measuredPosition();
  p.step(1.0, 0.0);
  p.reset(1.0);
  p.step(1.0, 0.0);
  EXPECT_EQ(p.measuredPosition(), first);
  EXPECT_EQ(first - 1.0, a[0]);
}

TEST(Imperfections, BadValuesAreLocatedErrors) {
  auto doc = JsonDoc::parse("{\"backlash_mm\": 0.01,\n \"noise_mm\": -0.1}", "axes.json");
  try {
    readParams(doc->root(), imperfectionsDesc(), {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(),
              "error: axes.json:2:14: noise_mm = -0.1 is out of range: needs 0 <= value <= 1 (mm)");
  }
  ParamValues bad = imp(0.01, 0, 0);
  bad.set("backlash_mm", std::nan(""));
  EXPECT_THROW(makeImperfectPlant(std::make_unique<Kinematic>(), bad, PlantContext{}), InputError);
}
