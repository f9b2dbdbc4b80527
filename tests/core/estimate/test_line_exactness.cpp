// On straight lines every model except the velocity model is the real contour
// error (SPEC section 4; seed 001 section III-1: eq 9 is exact on lines).
#include <gtest/gtest.h>

#include "estimate_fixtures.h"

using namespace cl;

namespace {

double lagOf(int k) { return 1.0 + 0.5 * std::sin(k / 37.0); }
double offsetOf(int k) { return 0.01 + 0.05 * std::sin(k / 23.0); }

}  // namespace

TEST(LineExactness, EveryModelButVelocityEqualsTheRealErrorIn2D) {
  auto line = geo::makeLine(Vec3(1, 2, 0), Vec3(31, 19, 0));
  auto run = test::makeRun(*line, 50, 1e-3, 600, lagOf, offsetOf);
  for (const char* name : {"tangent", "circle", "vector_estimate", "knot_point", "parametric"}) {
    auto est = test::make(name);
    est->reset(test::contextFor(*line, run));
    double worst = 0;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
      ContourEstimate e = est->update(run.samples[k]);
      if (k < 2) continue;  // the knot model's start-up samples (seed 001 step 0)
      double real = test::realSigned(*line, run.samples[k].pos);
      worst = std::max(worst, std::fabs(e.eps - real));
      ASSERT_NEAR(e.dir.norm(), 1.0, 1e-12) << name;
    }
    EXPECT_LT(worst, 1e-9) << name;
  }
}

TEST(LineExactness, TangentGainsAreMinusSinCos) {
  auto line = geo::makeLine(Vec3(0, 0, 0), Vec3(-3, 4, 0));  // theta with cos -0.6, sin 0.8
  auto run = test::makeRun(*line, 20, 1e-3, 50, [](int) { return 0.3; }, [](int) { return 0.1; });
  auto est = test::make("tangent");
  est->reset(test::contextFor(*line, run));
  ContourEstimate e = est->update(run.samples[40]);
  EXPECT_NEAR(e.dir.x(), -0.8, 1e-15);
  EXPECT_NEAR(e.dir.y(), -0.6, 1e-15);
  // The tool is 0.1 mm left of travel: negative (SPEC section 9).
  EXPECT_NEAR(e.eps, -0.1, 1e-12);
}

TEST(LineExactness, ThreeDModelsEqualTheRealErrorOnA3DLine) {
  auto line = geo::makeLine(Vec3(0, 0, 0), Vec3(20, 10, 15));
  auto run = test::makeRun(*line, 40, 1e-3, 500, lagOf, offsetOf, [](int k) { return 0.03 * std::cos(k / 19.0); }, 3);
  for (const char* name : {"tangent", "vector_estimate", "knot_point", "parametric"}) {
    auto est = test::make(name);
    est->reset(test::contextFor(*line, run, 3));
    double worst = 0;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
      ContourEstimate e = est->update(run.samples[k]);
      // Skip the start, where the tool still sits at the start point and its z
      // offset puts its foot on the line before the segment begins.
      if (40 * 1e-3 * static_cast<double>(k) - lagOf(static_cast<int>(k)) < 0.5) continue;
      const Vec3& p = run.samples[k].pos;
      double real = test::realSigned(*line, p);
      worst = std::max(worst, std::fabs(e.eps - real));
      // The vector runs from the tool to its foot on the path; eps * dir is that vector.
      geo::Nearest nr = line->nearest(p);
      ASSERT_LT((e.vec - (nr.point - p)).norm(), 1e-9) << name << " k=" << k;
      ASSERT_LT((e.eps * e.dir - e.vec).norm(), 1e-12) << name;
      ASSERT_NEAR(e.dir.norm(), 1.0, 1e-12) << name;
    }
    EXPECT_LT(worst, 1e-9) << name;
  }
}
