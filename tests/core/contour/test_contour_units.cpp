// The contour controllers one sample at a time: the split of seed 001 Fig. 8, the
// discrete PID, Koren & Lo's gains and the distributor of seed 002 Fig. 2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "control/ccc.h"
#include "control/cec.h"
#include "control/vgccc.h"
#include "estimate/circle.h"
#include "geometry/curves.h"

using namespace cl;

namespace {

ParamValues values(const ModelDesc& d, std::initializer_list<std::pair<const char*, double>> nums,
                   const char* inject = nullptr) {
  ParamValues v = defaultValues(d);
  for (const auto& [k, x] : nums) v.set(k, x);
  if (inject) v.setText("inject", inject);
  return v;
}

SampleState sample2D() {
  SampleState s;
  s.naxes = 2;
  s.err = Vec3(0.3, -0.1, 0);
  return s;
}

ContourEstimate estimate(double eps, const Vec3& dir, const Vec3& vec) {
  ContourEstimate e;
  e.eps = eps;
  e.dir = dir;
  e.vec = vec;
  return e;
}

}  // namespace

TEST(CccUnits, CorrectionIsGainTimesEstimateAlongTheGains) {
  CrossCoupledController c(values(cccDesc(), {{"gain", 2.5}}));
  c.reset(ContourControllerContext{1e-3, 2, nullptr}, false);
  SampleState s = sample2D();
  ContourEstimate e = estimate(0.04, Vec3(-0.6, 0.8, 0), Vec3::Zero());
  const ContourCorrection cc = c.correct(s, e);
  const Vec3 ce = cc.error;
  EXPECT_DOUBLE_EQ(ce.x(), 2.5 * 0.04 * -0.6);
  EXPECT_DOUBLE_EQ(ce.y(), 2.5 * 0.04 * 0.8);
  EXPECT_EQ(ce.z(), 0.0);
  EXPECT_EQ(cc.output, Vec3::Zero());
}

TEST(CccUnits, InjectOutputMovesTheCorrectionAfterTheAxisControllers) {
  CrossCoupledController c(values(cccDesc(), {{"gain", 2.0}}, "output"));
  c.reset(ContourControllerContext{1e-3, 2, nullptr}, false);
  SampleState s = sample2D();
  ContourEstimate e = estimate(0.1, Vec3(1, 0, 0), Vec3::Zero());
  const ContourCorrection cc = c.correct(s, e);
  EXPECT_EQ(cc.error, Vec3::Zero());
  EXPECT_EQ(cc.output, Vec3(0.2, 0, 0));
}

TEST(CccUnits, PidIsTheBackwardRectangleAndBackwardDifference) {
  const double T = 2e-3;
  CrossCoupledController c(values(cccDesc(), {{"gain", 2.0}, {"kp", 1.5}, {"ki", 10.0}, {"kd", 0.05}}));
  c.reset(ContourControllerContext{T, 2, nullptr}, false);
  SampleState s = sample2D();
  const double eps[] = {0.01, 0.03, -0.02, 0.0};
  double integral = 0, prev = 0;
  for (int k = 0; k < 4; ++k) {
    integral += 10.0 * T * eps[k];
    const double d = k == 0 ? 0.0 : 0.05 * (eps[k] - prev) / T;
    prev = eps[k];
    const double expect = 2.0 * (1.5 * eps[k] + integral + d);
    EXPECT_NEAR(c.correct(s, estimate(eps[k], Vec3(0, 1, 0), Vec3::Zero())).error.y(), expect, 1e-15) << k;
  }
  // A fresh run starts from zero state.
  c.reset(ContourControllerContext{T, 2, nullptr}, false);
  EXPECT_NEAR(c.correct(s, estimate(0.01, Vec3(0, 1, 0), Vec3::Zero())).error.y(), 2.0 * (1.5 * 0.01 + 10.0 * T * 0.01),
              1e-15);
}

TEST(CccUnits, ZeroGainGivesAnExactZero) {
  CrossCoupledController c(values(cccDesc(), {{"gain", 0.0}, {"ki", 50.0}, {"kd", 1.0}}));
  c.reset(ContourControllerContext{1e-3, 2, nullptr}, false);
  SampleState s = sample2D();
  for (double eps : {0.5, -0.25, 1e-3}) {
    Vec3 ce = c.correct(s, estimate(eps, Vec3(-0.6, 0.8, 0), Vec3::Zero())).error;
    EXPECT_EQ(ce.x() + 1.0, 1.0);
    EXPECT_EQ(ce.y() + 1.0, 1.0);
  }
}

TEST(VgcccUnits, SplitsWithKorenAndLosVariableGains) {
  // Clockwise circle of radius 10: kappa = -0.1; reference at angle 0 (tangent -y).
  auto circle = geo::makeArc({Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 10.0, 0.0, -2 * std::numbers::pi, 0.0});
  VariableGainCcc c(values(vgcccDesc(), {{"gain", 3.0}}));
  c.reset(ContourControllerContext{1e-3, 2, circle.get()}, false);
  SampleState s = sample2D();
  s.refU = circle->u0();
  s.ref = circle->start();
  const Vec3 t = circle->tangent(s.refU);
  ASSERT_NEAR(t.y(), -1.0, 1e-15);
  // Whatever model supplies eps, the split is K_r = (-sin + kappa e_x / 2, cos + kappa e_y / 2).
  Vec3 ce = c.correct(s, estimate(0.02, Vec3(9, 9, 0), Vec3::Zero())).error;
  EXPECT_NEAR(ce.x(), 3.0 * 0.02 * (1.0 - 0.1 * 0.3 / 2), 1e-15);
  EXPECT_NEAR(ce.y(), 3.0 * 0.02 * (0.0 - 0.1 * -0.1 / 2), 1e-15);
}

TEST(CecUnits, DistributesAlongTheContourErrorVector) {
  ContourErrorController c(values(cecDesc(), {{"kp", 7.0}, {"ki", 0.0}, {"kd", 0.0}, {"signed", 1.0}}));
  c.reset(ContourControllerContext{1e-3, 3, nullptr}, false);
  SampleState s;
  s.naxes = 3;
  // Tool 0.05 mm off the path along (0.6, 0, -0.8), right of travel.
  ContourEstimate e = estimate(0.05, Vec3(0.6, 0, -0.8), 0.05 * Vec3(0.6, 0, -0.8));
  const ContourCorrection cc = c.correct(s, e);
  EXPECT_EQ(cc.error, Vec3::Zero());  // inject = output
  const Vec3 co = cc.output;
  EXPECT_NEAR(co.x(), 7.0 * 0.05 * 0.6, 1e-15);
  EXPECT_NEAR(co.y(), 0.0, 1e-15);
  EXPECT_NEAR(co.z(), 7.0 * 0.05 * -0.8, 1e-15);
}

TEST(CecUnits, TwoAxesGetNoZCorrection) {
  ContourErrorController c(values(cecDesc(), {}));
  c.reset(ContourControllerContext{1e-3, 2, nullptr}, false);
  SampleState s = sample2D();
  const ContourCorrection cc = c.correct(s, estimate(0.05, Vec3(0, 0.6, 0.8), 0.05 * Vec3(0, 0.6, 0.8)));
  EXPECT_GT(std::fabs(cc.output.y()), 0.0);  // the correction itself is real
  EXPECT_EQ(cc.output.z(), 0.0);
  EXPECT_EQ(cc.error, Vec3::Zero());
}

TEST(CecUnits, SignedIntegralUnwindsWhenTheToolCrossesThePath) {
  // The tool sits 0.01 mm right of the path for 100 samples, then 0.01 mm left.
  auto run = [](bool isSigned) {
    ParamValues v = values(cecDesc(), {{"kp", 0.0}, {"ki", 50.0}, {"kd", 0.0}, {"signed", isSigned ? 1.0 : 0.0}});
    ContourErrorController c(v);
    c.reset(ContourControllerContext{1e-3, 2, nullptr}, false);
    SampleState s = sample2D();
    Vec3 out;
    for (int k = 0; k < 200; ++k) {
      const double eps = k < 100 ? 0.01 : -0.01;
      const Vec3 n(0, 1, 0);  // left normal; the vector tool -> path is eps n
      out = c.correct(s, estimate(eps, n, eps * n)).output;
    }
    return out.y();
  };
  // Signed: the integral returns to zero. Magnitude (as printed): it has doubled and
  // now pushes along the new vector (down), as hard as ever.
  EXPECT_NEAR(run(true), 0.0, 1e-15);
  EXPECT_NEAR(run(false), -50.0 * 1e-3 * 0.01 * 200, 1e-12);
}

TEST(CecUnits, WithoutAnInjectKeyTheCorrectionEntersAtTheOutputAsDescribed) {
  // Values built in code that leave "inject" out get cecDesc()'s default (output),
  // the same as a scenario file that leaves it out.
  ParamValues v;
  v.set("kp", 2.0);
  v.set("ki", 0.0);
  v.set("kd", 0.0);
  v.set("signed", 1.0);
  ContourErrorController c(v);
  EXPECT_EQ(c.inject(), Inject::Output);
  c.reset(ContourControllerContext{1e-3, 2, nullptr}, false);
  SampleState s = sample2D();
  const Vec3 n(0, 1, 0);
  const ContourCorrection cc = c.correct(s, estimate(0.01, n, 0.01 * n));
  EXPECT_EQ(cc.error, Vec3::Zero());
  EXPECT_NEAR(cc.output.y(), 2.0 * 0.01, 1e-15);
  // The cross-coupled controllers' default stays error.
  EXPECT_EQ(CrossCoupledController(ParamValues{}).inject(), Inject::Error);
}
