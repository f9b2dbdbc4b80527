// The estimator table: names, descriptions, 2-D/3-D flags, factories.
#include <gtest/gtest.h>

#include <numbers>

#include "estimate/estimate_math.h"
#include "estimate_fixtures.h"
#include "util/error.h"

using namespace cl;

TEST(EstimatorTable, HoldsTheSixModelsInOrder) {
  std::vector<std::string> names;
  for (const auto& e : estimatorTable()) names.push_back(e.desc->type);
  EXPECT_EQ(names, (std::vector<std::string>{"tangent", "circle", "velocity", "vector_estimate", "knot_point",
                                             "parametric"}));
  for (const auto* d : estimatorDescs()) {
    EXPECT_EQ(d->family, "estimator");
    EXPECT_FALSE(d->label.empty());
    EXPECT_NE(d->doc.find("seed"), std::string::npos) << d->type << ": the doc cites its source";
  }
}

TEST(EstimatorTable, FactoriesGiveTheNamedModelWithItsDimensionFlag) {
  const std::vector<std::pair<std::string, bool>> expect = {
      {"tangent", true}, {"circle", false}, {"velocity", false},
      {"vector_estimate", true}, {"knot_point", true}, {"parametric", true}};
  for (const auto& [name, threeD] : expect) {
    auto e = test::make(name);
    EXPECT_EQ(e->name(), name);
    EXPECT_EQ(e->supports3D(), threeD) << name;
  }
}

TEST(EstimatorTable, UnknownNameIsAnInputError) {
  try {
    makeEstimator(ModelConfig{"osculating", {}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "unknown estimator 'osculating'");
  }
}

TEST(EstimatorTable, ParametersAreDeclaredOnce) {
  const ModelDesc* kp = findModel(estimatorDescs(), "knot_point");
  ASSERT_NE(kp->find("memory"), nullptr);
  EXPECT_EQ(kp->find("memory")->def, 1024);
  const ModelDesc* pa = findModel(estimatorDescs(), "parametric");
  for (const char* k : {"window_mm", "newton_iterations", "bisection_iterations", "tolerance_mm"})
    EXPECT_NE(pa->find(k), nullptr) << k;
  const ModelDesc* ci = findModel(estimatorDescs(), "circle");
  ASSERT_NE(ci->find("form"), nullptr);
  EXPECT_EQ(ci->find("form")->defText, "taylor");
}

TEST(EstimatorTable, CircleFormParameterSelectsEquation10Or12) {
  // Tool 1 mm outside a 10 mm circle, no lag: eq 10 gives 1 exactly, eq 12 adds |e|^2 / 2R.
  auto c = geo::makeArc({Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 10.0, 0.0, 2 * std::numbers::pi, 0.0});
  auto run = test::makeRun(*c, 10, 1e-3, 2, [](int) { return 0.0; }, [](int) { return -1.0; });
  ParamValues exact;
  exact.setText("form", "exact");
  auto ex = makeEstimator(ModelConfig{"circle", exact});
  auto ta = test::make("circle");
  ex->reset(test::contextFor(*c, run));
  ta->reset(test::contextFor(*c, run));
  EXPECT_NEAR(ex->update(run.samples[1]).eps, 1.0, 1e-12);
  EXPECT_NEAR(ta->update(run.samples[1]).eps, 1.0 + 1.0 / 20.0, 1e-12);
}

TEST(EstimatorTable, BatchRunEqualsSampleBySample) {
  auto c = geo::makeParabola(0.5, 0, 0, -3, 3);
  auto run = test::makeRun(*c, 40, 1e-3, 200, [](int k) { return 0.4 + 0.001 * k; },
                           [](int k) { return 0.02 * std::sin(0.05 * k); });
  // A trace with the same samples.
  std::vector<double> t, rx, ry, vx, vy, ax, ay, u, px, py;
  for (const auto& s : run.samples) {
    t.push_back(s.t);
    rx.push_back(s.ref.x());
    ry.push_back(s.ref.y());
    vx.push_back(s.refVel.x());
    vy.push_back(s.refVel.y());
    ax.push_back(s.refAcc.x());
    ay.push_back(s.refAcc.y());
    u.push_back(s.refU);
    px.push_back(s.pos.x());
    py.push_back(s.pos.y());
  }
  TraceView tv;
  tv.n = t.size();
  tv.T = 1e-3;
  tv.t = t.data();
  tv.ref[0] = rx.data();
  tv.ref[1] = ry.data();
  tv.refVel[0] = vx.data();
  tv.refVel[1] = vy.data();
  tv.refAcc[0] = ax.data();
  tv.refAcc[1] = ay.data();
  tv.refU = u.data();
  tv.pos[0] = px.data();
  tv.pos[1] = py.data();
  for (const auto* d : estimatorDescs()) {
    auto a = test::make(d->type), b = test::make(d->type);
    a->reset(test::contextFor(*c, run));
    b->reset(test::contextFor(*c, run));
    std::vector<double> batch;
    a->runBatch(tv, batch);
    ASSERT_EQ(batch.size(), run.samples.size());
    for (std::size_t k = 0; k < batch.size(); ++k) {
      SampleState s = tv.sample(k);
      ASSERT_EQ(batch[k], b->update(s).eps) << d->type << " k=" << k;
    }
  }
}

TEST(ReferenceFrame, ReadsTheCurveFromTheReferenceDerivatives) {
  // The models take the path's tangent and curvature at the reference point from
  // the interpolator's velocity and acceleration; they must be the curve's own.
  std::vector<std::unique_ptr<geo::Curve>> curves;
  curves.push_back(geo::makeParabola(1.0 / 15.0, 15, -15, 0, 30));
  curves.push_back(geo::makeInvolute(Vec3::Zero(), 5, 0.3, 6.0));
  curves.push_back(geo::makeBezier({Vec3(0, 0, 0), Vec3(50, -200, 0), Vec3(150, 200, 0), Vec3(0, 0, 0)}));
  curves.push_back(geo::makeBezier({Vec3(0, 0, 0), Vec3(10, -20, 5), Vec3(30, 20, -5), Vec3(40, 0, 10)}));
  for (const auto& c : curves) {
    for (int i = 1; i < 20; ++i) {
      SampleState s;
      s.refU = c->u0() + (c->u1() - c->u0()) * i / 20.0;
      s.ref = c->point(s.refU);
      test::referenceDerivatives(*c, s.refU, 60, s.refVel, s.refAcc);
      est::LocalFrame a = est::referenceFrame(s, *c), b = est::frameAt(*c, s.refU);
      ASSERT_LT((a.t - c->tangent(s.refU)).norm(), 1e-14);
      ASSERT_NEAR(a.kappaXY, c->signedCurvatureXY(s.refU), 1e-12 * (1 + std::fabs(b.kappaXY)));
      ASSERT_NEAR(a.kappa, c->curvature(s.refU), 1e-12 * (1 + b.kappa));
      ASSERT_LT((a.normal - b.normal).norm(), 1e-10);
      // At rest the curve itself is evaluated.
      s.refVel.setZero();
      s.refAcc.setZero();
      est::LocalFrame r = est::referenceFrame(s, *c);
      ASSERT_EQ(r.kappaXY, b.kappaXY);
      ASSERT_EQ(r.t, b.t);
    }
  }
}

TEST(EstimatorTable, TheThreeDCapabilityIsTheRowsFlag) {
  // One place says whether a model handles 3-D paths: its registry row. The
  // instance reports the row, and the validator's hint lists the rows that say yes.
  for (const auto& e : estimatorTable()) {
    auto m = e.make(defaultValues(*e.desc));
    EXPECT_EQ(m->supports3D(), e.supports3D) << e.desc->type;
    EXPECT_EQ(findEstimator(e.desc->type), &e);
  }
  EXPECT_EQ(findEstimator("osculating"), nullptr);
  EXPECT_EQ(estimators3DList(), "tangent, vector_estimate, knot_point or parametric");
}
