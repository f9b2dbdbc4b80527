// On a circle the tangent model misses the bend of the path over the along-track
// lag, an error of |e|^2 / (2R) (seed 001 Fig. 3(b), eq 11); Koren's circle model
// carries exactly that term (eq 12) and the exact form (eq 10) is the real error.
#include <gtest/gtest.h>

#include <numbers>

#include "estimate_fixtures.h"

using namespace cl;

namespace {

std::unique_ptr<geo::Curve> circle(double R, bool ccw) {
  const double turn = 2 * std::numbers::pi;
  return geo::makeArc({Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), R, 0.0, ccw ? turn : -turn, 0.0});
}

ContourEstimate at(const char* name, const geo::Curve& c, const test::SyntheticRun& run, std::size_t k,
                   const ParamValues* pv = nullptr) {
  const ModelDesc* d = findModel(estimatorDescs(), name);
  auto e = makeEstimator(ModelConfig{name, pv ? *pv : defaultValues(*d)});
  e->reset(test::contextFor(c, run));
  ContourEstimate out;
  for (std::size_t i = 0; i <= k; ++i) out = e->update(run.samples[i]);
  return out;
}

}  // namespace

TEST(CircleModels, ToolOnTheCircleTangentErrorIsESquaredOver2R) {
  const double R = 10;
  for (bool ccw : {true, false}) {
    auto c = circle(R, ccw);
    for (double lag : {0.25, 0.5, 1.0, 2.0}) {
      auto run = test::makeRun(*c, 62, 1e-3, 401, [&](int) { return lag; }, [](int) { return 0.0; });
      const SampleState& s = run.samples[400];
      const double e2 = s.err.squaredNorm();
      // Real error 0: the tool is on the path.
      ASSERT_NEAR(test::realSigned(*c, s.pos), 0.0, 1e-12);
      // Tangent: the chord's normal part, -sgn(kappa) |e|^2 / 2R (inside of the turn).
      const double expectTangent = (ccw ? -1.0 : 1.0) * e2 / (2 * R);
      EXPECT_NEAR(at("tangent", *c, run, 400).eps, expectTangent, 1e-12) << "lag " << lag;
      EXPECT_NEAR(at("circle", *c, run, 400).eps, 0.0, 1e-12) << "lag " << lag;
      ParamValues exact;
      exact.setText("form", "exact");
      EXPECT_NEAR(at("circle", *c, run, 400, &exact).eps, 0.0, 1e-12);
      EXPECT_NEAR(at("vector_estimate", *c, run, 400).eps, 0.0, 1e-12);
    }
  }
}

TEST(CircleModels, TangentErrorGrowsQuadraticallyCircleModelStaysSmall) {
  auto c = circle(10, true);
  const double offset = -0.02;  // 20 um outside the circle (right of travel)
  auto errAt = [&](const char* name, double lag) {
    auto run = test::makeRun(*c, 62, 1e-3, 301, [&](int) { return lag; }, [&](int) { return offset; });
    const SampleState& s = run.samples[300];
    return at(name, *c, run, 300).eps - test::realSigned(*c, s.pos);
  };
  const double t1 = errAt("tangent", 1.0), t2 = errAt("tangent", 2.0);
  EXPECT_NEAR(t2 / t1, 4.0, 0.05);
  EXPECT_NEAR(t1, -1.0 / 20.0, 0.005);  // about e^2 / 2R
  for (double lag : {1.0, 2.0}) {
    // What eq 12 leaves out is of order eps^2 / 2R and eps e_t^2 / 2R^2 (seed 001
    // eq 11): a few 1e-4 mm here, against 0.05-0.2 mm for the tangent model.
    EXPECT_LT(std::fabs(errAt("circle", lag)), 0.01 * std::fabs(errAt("tangent", lag))) << lag;
    EXPECT_LT(std::fabs(errAt("vector_estimate", lag)), 1e-12) << lag;
  }
}

TEST(CircleModels, ExactFormAndVectorModelAreTheDistanceToTheCircle) {
  for (bool ccw : {true, false}) {
    auto c = circle(5, ccw);
    auto run = test::makeRun(*c, 50, 1e-3, 500, [](int k) { return 0.8 + 0.3 * std::sin(k / 50.0); },
                             [](int k) { return 0.05 * std::sin(k / 31.0); });
    ParamValues exact;
    exact.setText("form", "exact");
    auto ex = makeEstimator(ModelConfig{"circle", exact});
    auto ve = test::make("vector_estimate");
    ex->reset(test::contextFor(*c, run));
    ve->reset(test::contextFor(*c, run));
    for (const auto& s : run.samples) {
      const double real = test::realSigned(*c, s.pos);
      ASSERT_NEAR(ex->update(s).eps, real, 1e-12);
      ContourEstimate v = ve->update(s);
      ASSERT_NEAR(v.eps, real, 1e-12);
      ASSERT_LT((v.vec - (c->nearest(s.pos).point - s.pos)).norm(), 1e-12);
    }
  }
}

TEST(CircleModels, KorenGainsAreTable1WithTheSignedCurvature) {
  auto c = circle(10, false);  // clockwise: kappa = -1/10
  auto run = test::makeRun(*c, 62, 1e-3, 201, [](int) { return 1.2; }, [](int) { return 0.01; });
  const SampleState& s = run.samples[200];
  ContourEstimate e = at("circle", *c, run, 200);
  const Vec3 t = c->tangent(s.refU);
  const double kappa = -0.1;
  EXPECT_NEAR(e.dir.x(), -t.y() + kappa * s.err.x() / 2, 1e-14);
  EXPECT_NEAR(e.dir.y(), t.x() + kappa * s.err.y() / 2, 1e-14);
  // eq 12 is K_r . e.
  EXPECT_NEAR(e.eps, e.dir.x() * s.err.x() + e.dir.y() * s.err.y(), 1e-14);
}
