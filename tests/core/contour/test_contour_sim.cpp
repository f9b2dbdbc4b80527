// Contour controllers in closed loop: G = 0 is the axis controllers alone bit for
// bit, the CCC reduces the error on the 45 deg line of seed 001 Fig. 11, and the
// controllers work with every estimator, in 2-D and (CEC) in 3-D.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "contour_fixtures.h"

using namespace cl;

namespace {

const char* kCircle = R"({"type": "circle", "center": [0, 0], "radius": 10, "start_deg": 0, "ccw": true, "turns": 1})";
const char* kLine45 = R"({"type": "line", "from": [0, 0], "to": [30, 30]})";

std::string ccc(const std::string& estimator, double gain, const std::string& extra = "") {
  return R"({"estimator": ")" + estimator + R"(", "controller": {"type": "ccc", "gain": )" + std::to_string(gain) +
         extra + "}}";
}

}  // namespace

TEST(ContourSim, CccWithZeroGainIsThePidOnlyRunBitForBit) {
  for (const char* inject : {"error", "output"}) {
    auto base = test::run(test::scenario(kCircle, 62, test::seed001Axes()));
    auto zero = test::run(test::scenario(kCircle, 62, test::seed001Axes(),
                                         ccc("knot_point", 0.0, std::string(R"(, "ki": 30, "inject": ")") + inject + "\"")));
    ASSERT_EQ(base.trace.size(), zero.trace.size());
    for (std::size_t k = 0; k < base.trace.size(); ++k)
      for (int a = 0; a < 2; ++a) {
        ASSERT_EQ(base.trace.pos[a][k], zero.trace.pos[a][k]) << inject << " k=" << k;
        ASSERT_EQ(base.trace.u[a][k], zero.trace.u[a][k]) << inject << " k=" << k;
      }
    EXPECT_EQ(base.metrics.contour.ise, zero.metrics.contour.ise);
  }
}

TEST(ContourSim, CccShrinksTheLineErrorAsTheGainGrows) {
  // Seed 001 Fig. 11: the 45 deg line at 44 mm/s with the mismatched axes of Table 2;
  // all models are exact on a line, so any will do.
  double prevIse = 1e300, first = 0;
  for (double g : {0.0, 1.0, 2.0, 5.0, 10.0}) {
    auto r = test::run(test::scenario(kLine45, 44, test::seed001Axes(), ccc("tangent", g)));
    if (g == 0) first = r.metrics.contour.ise;
    EXPECT_LT(r.metrics.contour.ise, prevIse) << "G = " << g;
    prevIse = r.metrics.contour.ise;
  }
  EXPECT_LT(prevIse, 0.05 * first);
}

TEST(ContourSim, EveryEstimatorDrivesTheCcc) {
  // The controller only needs eps and the direction gains, which every model gives.
  auto base = test::run(test::scenario(kCircle, 62, test::seed001Axes()));
  for (const char* est : {"tangent", "circle", "velocity", "vector_estimate", "knot_point", "parametric"}) {
    auto r = test::run(test::scenario(kCircle, 62, test::seed001Axes(), ccc(est, 2.0)));
    EXPECT_LT(r.metrics.contour.ise, base.metrics.contour.ise) << est;
    // The trace records the estimate the controller used.
    double used = 0;
    for (double e : r.trace.epsControl) used = std::max(used, std::fabs(e));
    EXPECT_GT(used, 0.0) << est;
  }
}

TEST(ContourSim, VgcccWithTheCircleModelBeatsNoCouplingOnTheParabola) {
  const char* parabola = R"({"type": "parabola", "a": 0.06666666666666667, "h": 15, "k": -15, "x_from": 0, "x_to": 30})";
  auto base = test::run(test::scenario(parabola, 60, test::seed002Axes()));
  auto vg = test::run(test::scenario(parabola, 60, test::seed002Axes(),
                                     R"({"estimator": "circle", "controller": {"type": "vgccc", "gain": 1}})"));
  EXPECT_LT(vg.metrics.contour.peak, base.metrics.contour.peak);
  // By a factor: seed 002 prints no P-only run of the parabola; on this set-up ours
  // lowers the peak to 0.75 and the RMS to 0.68 of the uncoupled run (the paper's own
  // Table 2 set-up gives 0.48 / 0.50, docs/reproduction.md). Asserted with a margin.
  std::cout << "VG-CCC / P only: peak " << vg.metrics.contour.peak / base.metrics.contour.peak << ", rms "
            << vg.metrics.contour.rms / base.metrics.contour.rms << "\n";
  EXPECT_LT(vg.metrics.contour.peak, 0.85 * base.metrics.contour.peak);
  EXPECT_LT(vg.metrics.contour.rms, 0.8 * base.metrics.contour.rms);
}

TEST(ContourSim, CecWithTheParametricVectorWorksOnThreeAxes) {
  const char* helix = R"({"type": "helix", "center": [0, 0, 0], "radius": 5, "pitch": 4, "turns": 1.5, "ccw": true})";
  auto base = test::run(test::scenario(helix, 30, test::seed002Axes(true)));
  auto cec = test::run(test::scenario(helix, 30, test::seed002Axes(true),
                                      R"({"estimator": "parametric", "controller": {"type": "cec"}})"));
  EXPECT_EQ(cec.trace.naxes, 3);
  EXPECT_LT(cec.metrics.contour.peak, 0.25 * base.metrics.contour.peak);
  // The z axis is corrected too: the CEC changes the z effort by a real amount (0.59 of
  // its RMS here; an ulp passed the old EXPECT_NE). Its z tracking error is about the
  // uncoupled run's (the CEC lowers the contour error, not each axis's lag): within 10 %.
  ASSERT_EQ(cec.trace.size(), base.trace.size());
  double du = 0, u = 0;
  for (std::size_t k = 0; k < cec.trace.size(); ++k) {
    du += (cec.trace.u[2][k] - base.trace.u[2][k]) * (cec.trace.u[2][k] - base.trace.u[2][k]);
    u += base.trace.u[2][k] * base.trace.u[2][k];
  }
  std::cout << "z: rms(u_cec - u_base) / rms(u_base) = " << std::sqrt(du / u) << ", z tracking rms cec / base = "
            << cec.metrics.tracking[2].rms / base.metrics.tracking[2].rms << "\n";
  EXPECT_GT(std::sqrt(du / u), 0.2);
  EXPECT_LT(cec.metrics.tracking[2].rms, 1.1 * base.metrics.tracking[2].rms);
}
