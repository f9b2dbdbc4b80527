// The simulation loop as a whole: determinism, stability guard, 3 axes, cancel.
#include <gtest/gtest.h>

#include <atomic>

#include "sim_fixtures.h"

using namespace cl;

TEST(Simulation, IsDeterministic) {
  auto ls = test::scenario(R"({"type": "circle", "center": [0, 0], "radius": 10})", 62,
                           test::type1Axes(0.045, 10, 0.065, 11.5, 5));
  SimResult a = simulate(ls.scenario, *ls.path), b = simulate(ls.scenario, *ls.path);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t k = 0; k < a.trace.size(); ++k) {
    ASSERT_EQ(a.trace.pos[0][k], b.trace.pos[0][k]);
    ASSERT_EQ(a.trace.epsReal[k], b.trace.epsReal[k]);
  }
  EXPECT_EQ(a.metrics.contour.ise, b.metrics.contour.ise);
}

TEST(Simulation, DivergenceStopsWithAMessage) {
  // kp * K * T far beyond the stability limit of the sampled loop.
  auto ls = test::scenario(R"({"type": "line", "from": [0, 0], "to": [50, 0]})", 20,
                           test::type1Axes(0.045, 10, 0.065, 11.5, 5000));
  try {
    simulate(ls.scenario, *ls.path);
    FAIL() << "no divergence";
  } catch (const UnstableError& e) {
    std::string m = e.what();
    EXPECT_EQ(m.rfind("unstable: |error| exceeded 100 mm at t = ", 0), 0u) << m;
    EXPECT_EQ(m.substr(m.size() - 2), " s");
  }
}

TEST(Simulation, EpsRealIsTheDistanceAndSignFollowsTheConvention) {
  // CCW circle with lagging axes: the tool cuts inside (left of travel), so the
  // signed error is negative there (SPEC: positive when the tool is right of travel).
  auto ls = test::scenario(R"({"type": "circle", "center": [0, 0], "radius": 10})", 62,
                           test::type1Axes(0.045, 10, 0.045, 10, 5));
  SimResult r = simulate(ls.scenario, *ls.path);
  std::size_t k = r.trace.size() / 2;
  double radial = 10 - std::hypot(r.trace.pos[0][k], r.trace.pos[1][k]);
  EXPECT_NEAR(r.trace.epsReal[k], std::fabs(radial), 1e-12);
  EXPECT_EQ(r.trace.epsRealSigned[k] > 0, radial < 0);
}

TEST(Simulation, ThreeAxisHelix) {
  std::string axes = R"({"x": {"plant": {"type": "type1", "time_constant_s": 0.035, "gain_per_s": 10.3}, "controller": {"type": "pid", "kp": 1}},
    "y": {"plant": {"type": "type1", "time_constant_s": 0.03, "gain_per_s": 10.0}, "controller": {"type": "pid", "kp": 1}},
    "z": {"plant": {"type": "type1", "time_constant_s": 0.03, "gain_per_s": 10.0}, "controller": {"type": "pid", "kp": 1}}})";
  auto ls = test::scenario(R"({"type": "helix", "center": [0, 0, 0], "radius": 5, "pitch": 2, "turns": 2, "ccw": true})", 20,
                           axes);
  SimResult r = simulate(ls.scenario, *ls.path);
  EXPECT_EQ(r.trace.naxes, 3);
  EXPECT_GT(r.trace.pos[2].back(), 3.5);
  EXPECT_GT(r.metrics.contour.peak, 0);
}

TEST(Simulation, IterationsGiveOneEntryPerPassAndCancelStops) {
  auto ls = test::scenario(R"({"type": "line", "from": [0, 0], "to": [10, 10]})", 44,
                           test::type1Axes(0.045, 10, 0.065, 11.5, 5), R"(, "iterations": 3)");
  SimResult r = simulate(ls.scenario, *ls.path);
  ASSERT_EQ(r.metrics.iterations.size(), 3u);
  // Without learning every pass is the same.
  EXPECT_EQ(r.metrics.iterations[0].contour.ise, r.metrics.iterations[2].contour.ise);
  std::atomic<bool> cancel{true};
  SimOptions opt;
  opt.cancel = &cancel;
  EXPECT_THROW(simulate(ls.scenario, *ls.path, opt), Cancelled);
}
