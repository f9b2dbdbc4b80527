// Seed 002 Fig. 6(b): the 350th reference point of the parabola of eq 5 and the
// tool lagging behind it, where the circle model goes badly wrong.
#include <gtest/gtest.h>

#include "estimate_fixtures.h"

using namespace cl;

namespace {

struct Fig6 {
  std::unique_ptr<geo::Curve> path = geo::makeParabola(1.0 / 15.0, 15, -15, 0, 30);  // seed 002 eq 5
  SampleState s;
  test::SyntheticRun run;
  Fig6() {
    s.naxes = 2;
    s.refU = 13.738;  // u = x on this parabola
    s.ref = path->point(s.refU);
    s.pos = Vec3(8.490, -12.118, 0);
    s.err = s.ref - s.pos;
    test::referenceDerivatives(*path, s.refU, 60, s.refVel, s.refAcc);
    s.vel = s.refVel;
    run.samples.push_back(s);
    run.knots.push_back(s.ref);
    run.knotU.push_back(s.refU);
  }
  ContourEstimate eval(const std::string& name, const std::string& form = "") {
    const ModelDesc* d = findModel(estimatorDescs(), name);
    ParamValues pv = defaultValues(*d);
    if (!form.empty()) pv.setText("form", form);
    auto e = makeEstimator(ModelConfig{name, pv});
    e->reset(test::contextFor(*path, run));
    return e->update(s);
  }
};

}  // namespace

TEST(Seed002Fig6, ReferencePointAndRadiusOfCurvature) {
  Fig6 f;
  EXPECT_NEAR(f.s.ref.y(), -14.894, 5e-4);
  EXPECT_NEAR(1.0 / f.path->signedCurvatureXY(f.s.refU), 7.821, 5e-4);
}

TEST(Seed002Fig6, CircleModelSaysAbout0377WhereTheRealErrorIs0043) {
  Fig6 f;
  // Eq 10 on the osculating circle is the paper's 0.377 mm (the tool is outside the
  // circle: positive).
  EXPECT_NEAR(f.eval("circle", "exact").eps, 0.377, 1e-3);
  // Its Taylor form, eq 12 of seed 001, is 2.5 % higher here (|e| = 5.9 mm is not
  // small against R = 7.8 mm).
  EXPECT_NEAR(f.eval("circle", "taylor").eps, 0.3868, 1e-3);
  // The real error: 0.043 mm, and the tool is left of travel (inside the bend).
  const double real = test::realSigned(*f.path, f.s.pos);
  EXPECT_NEAR(real, -0.043, 1e-3);
  // The parametric model (seed 002's own) finds it.
  EXPECT_NEAR(f.eval("parametric").eps, real, 1e-9);
}
