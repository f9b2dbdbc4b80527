// The stages simulate() is composed of, each on its own: reference, control step,
// exact error, metrics, trace recorder, batch estimators -- and two compositions
// other than a simulation (a recorded run analysed again; a workspace reused).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/curves.h"
#include "sim/batch_estimators.h"
#include "sim/control_step.h"
#include "sim/exact_error.h"
#include "sim/reference_stage.h"
#include "sim/run_metrics.h"
#include "sim/trace_recorder.h"
#include "sim_fixtures.h"

using namespace cl;
using cl::sim::RefSample;

namespace {

io::LoadedScenario circle(const std::string& extra = "", double feed = 62) {
  return test::scenario(R"({"type": "circle", "center": [0, 0], "radius": 10})", feed,
                        test::type1Axes(0.045, 10, 0.065, 11.5, 5), extra);
}

}  // namespace

TEST(ReferenceStage, StreamsTheInterpolatorsKnotsThenHoldsTheEndWhileSettling) {
  auto ls = circle(R"(, "settle_time_s": 0.005)");
  const motion::ReferencePath all = motion::interpolate(*ls.path, sim::interpolatorSettings(ls.scenario), 1e-3);
  sim::ReferenceStage ref;
  ref.plan(ls.scenario, *ls.path);
  EXPECT_EQ(ref.settleSamples(), 5u);
  // The estimate bounds the count from above by at most 2 knots.
  EXPECT_GE(ref.estimatedSamples(), static_cast<double>(all.size() + 5));
  EXPECT_LE(ref.estimatedSamples(), static_cast<double>(all.size() + 7));
  for (int pass = 0; pass < 2; ++pass) {
    ref.setRecording(pass == 0);  // the second pass reads back what the first recorded
    ref.restart();
    RefSample rs;
    std::size_t k = 0;
    for (; ref.next(rs); ++k) {
      const std::size_t kr = std::min(k, all.size() - 1);
      ASSERT_EQ(rs.settling, k >= all.size()) << k;
      ASSERT_EQ(rs.knot->p, all.p[kr]) << k;  // bit for bit
      ASSERT_EQ(rs.knot->vel, all.vel[kr]) << k;
      ASSERT_EQ(rs.knot->u, all.u[kr]) << k;
      ASSERT_TRUE(rs.counted);
    }
    EXPECT_EQ(k, all.size() + 5);
    EXPECT_EQ(ref.maxChordError(), all.maxChordError);
  }
  // The chord error of a 62 mm step-per-second circle: (v T)^2 / (8 R).
  EXPECT_NEAR(all.maxChordError, std::pow(62e-3, 2) / 80.0, 1e-9);
}

TEST(ReferenceStage, RapidMovesOfAProgramAreNotCounted) {
  auto ls = test::scenario(R"({"type": "gcode", "text": "G1 X10 F600\nG0 X20\nG1 X30\nM2"})", 20,
                           test::type1Axes(0.045, 10, 0.065, 11.5, 5));
  sim::ReferenceStage ref;
  ref.plan(ls.scenario, *ls.path);
  ref.restart();
  RefSample rs;
  std::size_t rapid = 0, feed = 0;
  while (ref.next(rs)) {
    (rs.counted ? feed : rapid) += 1;
    const double x = rs.knot->p.x();
    if (x > 10.001 && x < 19.999) {
      ASSERT_FALSE(rs.counted) << x;
    }
    if (x < 9.999 || x > 20.001) {
      ASSERT_TRUE(rs.counted) << x;
    }
  }
  // 20 mm at F600 = 10 mm/s are counted; the 10 mm rapid (at the program's rapid
  // speed) is simulated but not counted.
  EXPECT_GT(rapid, 50u);
  EXPECT_NEAR(static_cast<double>(feed), 2000.0, 3.0);
}

TEST(ControlStep, ProportionalAxesAndTheCommandOfThePreviousSample) {
  // P control of type-1 axes: u = kp (ref - pos), with nothing else in the loop.
  auto ls = circle();
  sim::ControlStep step(ls.scenario, *ls.path);
  motion::Knot kn;
  kn.p = Vec3(10.0, 0.1, 0);
  kn.vel = Vec3(0, 62, 0);
  step.reset(Vec3(10.0, 0.0, 0), 1);
  sim::StepResult r0 = step.step(0, kn, false);
  EXPECT_EQ(r0.truePos, Vec3(10.0, 0.0, 0));
  EXPECT_EQ(r0.state.vel, Vec3::Zero());
  EXPECT_EQ(r0.state.lastInput, Vec3::Zero());
  EXPECT_DOUBLE_EQ(r0.applied.y(), 5 * 0.1);
  EXPECT_EQ(r0.applied.x(), 0.0);
  // The next sample sees what this one commanded (the neuro controller's sign
  // estimate reads it), and a settling sample has no reference velocity.
  sim::StepResult r1 = step.step(1, kn, true);
  EXPECT_EQ(r1.state.lastInput, r0.applied);
  EXPECT_EQ(r1.state.refVel, Vec3::Zero());
  EXPECT_GT(r1.truePos.y(), 0.0);  // the plant moved towards the reference
  EXPECT_NEAR(r1.state.vel.y(), r1.truePos.y() / 1e-3, 1e-9);
}

TEST(ControlStep, OneCorrectionCallFeedsBothSidesOfTheLoop) {
  // CCC with inject error: the correction enters the axis error, so with P axes
  // u = kp (e + c); with inject output it is added to u itself.
  for (const char* inject : {"error", "output"}) {
    auto ls = circle(std::string(R"(, "contour": {"estimator": "tangent", "controller": {"type": "ccc", "gain": 2, "inject": ")") +
                     inject + R"("}})");
    sim::ControlStep step(ls.scenario, *ls.path);
    motion::Knot kn;
    kn.p = Vec3(10.0, 0.0, 0);
    kn.vel = Vec3(0, 62, 0);
    kn.u = ls.path->u0();
    step.reset(Vec3(10.05, 0.0, 0), 1);  // 0.05 mm outside the circle: right of travel
    const sim::StepResult r = step.step(0, kn, false);
    EXPECT_NEAR(r.epsControl, 0.05, 1e-12);
    // The tangent model's gains at angle 0 of a ccw circle are (-sin, cos) of the tangent angle 90 deg.
    const double c = 2 * 0.05 * -1.0;  // x gain -1
    const double ex = -0.05;
    if (std::string(inject) == "error") EXPECT_NEAR(r.applied.x(), 5 * (ex + c), 1e-12) << inject;
    else EXPECT_NEAR(r.applied.x(), 5 * ex + c, 1e-12) << inject;
  }
}

TEST(ExactErrorStage, DistanceAndSideOfTheCirclesNormal) {
  auto c = geo::makeArc({Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 10.0, 0.0, 2 * std::numbers::pi, 0.0});
  sim::ExactErrorStage exact(*c);
  // Counter-clockwise: outside is right of travel (positive), inside left (negative).
  sim::ExactError out = exact(Vec3(12, 0, 0));
  EXPECT_NEAR(out.distance, 2.0, 1e-12);
  EXPECT_NEAR(out.signedEps, 2.0, 1e-12);
  sim::ExactError in = exact(Vec3(0, 9, 0));
  EXPECT_NEAR(in.distance, 1.0, 1e-12);
  EXPECT_NEAR(in.signedEps, -1.0, 1e-12);
  EXPECT_NEAR(c->point(in.u).y(), 10.0, 1e-9);
}

TEST(MetricsStage, StreamingStatsEqualErrorStatsBitForBit) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 0.01);
  std::vector<double> e(5000), ex(5000), ey(5000), ux(5000), uy(5000);
  std::vector<char> counted(5000);
  sim::MetricsStage ms(2);
  ms.beginPass();
  for (std::size_t k = 0; k < e.size(); ++k) {
    e[k] = std::fabs(g(rng));
    ex[k] = g(rng);
    ey[k] = g(rng);
    ux[k] = g(rng);
    uy[k] = g(rng);
    counted[k] = (k / 700) % 3 != 1;
    const double err[3] = {ex[k], ey[k], 0}, eff[3] = {ux[k], uy[k], 0};
    ms.add(sim::MetricSample{counted[k] != 0, e[k], err, eff});
  }
  Metrics m;
  ms.endPass(1, m);
  ms.finish(m);
  const ErrorStats want = errorStats(e, &counted);
  EXPECT_EQ(m.contour.peak, want.peak);
  EXPECT_EQ(m.contour.mean, want.mean);
  EXPECT_EQ(m.contour.rms, want.rms);
  EXPECT_EQ(m.contour.ise, want.ise);
  EXPECT_EQ(m.iterations.at(0).contour.ise, want.ise);
  EXPECT_EQ(m.tracking[1].rms, errorStats(ey, &counted).rms);
  EXPECT_EQ(m.effortRms[0], errorStats(ux).rms);  // effort counts every sample
  EXPECT_EQ(m.samples, 5000u);
  EXPECT_EQ(m.feedSamples, static_cast<std::size_t>(std::count(counted.begin(), counted.end(), 1)));
  EXPECT_LT(m.feedSamples, m.samples);
}

TEST(TraceRecorder, AppendsRowsAndKeepsItsCapacityForTheNextPass) {
  Trace tr;
  sim::TraceRecorder rec;
  rec.begin(tr, 2, 0, 100);
  const double* before = tr.t.data();
  SampleState st;
  st.ref = Vec3(1, 2, 0);
  st.pos = Vec3(0.5, 1.5, 0);
  const Vec3 truePos(0.75, 1.25, 0), applied(3, 4, 0);
  for (int k = 0; k < 100; ++k)
    rec.add(sim::TraceRow{k * 1e-3, 0.5, &st, truePos.data(), applied.data(), 0.1, -0.1, 0.4, 0.2, k % 2 == 0});
  EXPECT_EQ(tr.size(), 100u);
  EXPECT_EQ(tr.t.data(), before);  // no reallocation while filling the reserved rows
  EXPECT_EQ(tr.err[0][5], 1 - 0.75);  // tracking error against the true position
  EXPECT_EQ(tr.meas[1][5], 1.5);
  EXPECT_EQ(tr.u[1][7], 4.0);
  const std::vector<char>* counted = rec.counted();
  ASSERT_NE(counted, nullptr);
  if (counted) {
    EXPECT_EQ(counted->at(3), 0);
  }
  rec.begin(tr, 2, 0, 100);
  EXPECT_EQ(tr.size(), 0u);
  EXPECT_EQ(tr.t.data(), before);
  EXPECT_EQ(rec.counted(), nullptr);
  const TraceView v = rec.view(1e-3);
  EXPECT_EQ(v.n, 0u);
}

// A recorded run analysed again without simulating -- reference = the recorded
// commanded samples, positions = the recorded (ideal, so also measured) ones:
// exact error, metrics and batch estimators give the simulation's own numbers.
TEST(Pipeline, ARecordedRunAnalysedAgainGivesTheSameMetrics) {
  auto ls = circle(R"(, "compare_estimators": ["tangent", "circle", "knot_point"])");
  const SimResult sim = simulate(ls.scenario, *ls.path);
  const Trace& tr = sim.trace;
  sim::ExactErrorStage exact(*ls.path);
  sim::MetricsStage metrics(2);
  Trace rows;
  sim::TraceRecorder rec;
  rec.begin(rows, 2, 0, tr.size());
  metrics.beginPass();
  for (std::size_t k = 0; k < tr.size(); ++k) {
    SampleState st;
    st.ref = Vec3(tr.ref[0][k], tr.ref[1][k], 0);
    st.refVel = Vec3(tr.refVel[0][k], tr.refVel[1][k], 0);
    st.refAcc = Vec3(tr.refAcc[0][k], tr.refAcc[1][k], 0);
    st.pos = Vec3(tr.meas[0][k], tr.meas[1][k], 0);
    const Vec3 pos(tr.pos[0][k], tr.pos[1][k], 0), u(tr.u[0][k], tr.u[1][k], 0);
    const sim::ExactError ee = exact(pos);
    const double err[3] = {st.ref.x() - pos.x(), st.ref.y() - pos.y(), 0};
    metrics.add(sim::MetricSample{true, ee.distance, err, u.data()});
    rec.add(sim::TraceRow{tr.t[k], tr.refU[k], &st, pos.data(), u.data(), ee.distance, ee.signedEps, ee.u, 0, true});
  }
  Metrics m;
  metrics.endPass(1, m);
  metrics.finish(m);
  EXPECT_EQ(m.contour.ise, sim.metrics.contour.ise);
  EXPECT_EQ(m.contour.peak, sim.metrics.contour.peak);
  EXPECT_EQ(m.tracking[0].rms, sim.metrics.tracking[0].rms);
  EXPECT_EQ(rows.epsRealSigned, tr.epsRealSigned);
  EstimatorContext ctx;
  ctx.curve = ls.path.get();
  ctx.T = 1e-3;
  ctx.naxes = 2;
  sim::runBatchEstimators(ls.scenario, sim::BatchInput{rec.view(1e-3), &rows.epsRealSigned, nullptr, ctx},
                          rows.models, m.estimators);
  ASSERT_EQ(m.estimators.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m.estimators[i].name, sim.metrics.estimators[i].name);
    EXPECT_EQ(m.estimators[i].iseDiff, sim.metrics.estimators[i].iseDiff) << m.estimators[i].name;
    EXPECT_EQ(rows.models[i].eps, tr.models[i].eps);
  }
  EXPECT_GT(m.estimators[0].iseDiff, 0.0);
}

TEST(Pipeline, AWorkspaceReusedForManyRunsGivesTheSameResults) {
  auto ls = circle(R"(, "compare_estimators": ["tangent"])");
  SimOptions opt;
  opt.recordTrace = false;
  const SimResult fresh = simulate(ls.scenario, *ls.path, opt);
  SimWorkspace ws;
  for (int run = 0; run < 3; ++run) {
    const SimResult r = simulate(ls.scenario, *ls.path, opt, ws);
    EXPECT_EQ(r.trace.size(), 0u);  // no trace asked for
    EXPECT_EQ(r.metrics.contour.ise, fresh.metrics.contour.ise);
    EXPECT_EQ(r.metrics.estimators.at(0).iseDiff, fresh.metrics.estimators.at(0).iseDiff);
  }
}

TEST(Pipeline, SeveralPassesEqualOnePassEachWithoutLearning) {
  auto one = circle(R"(, "settle_time_s": 0.01)");
  auto three = circle(R"(, "settle_time_s": 0.01, "iterations": 3)");
  const SimResult a = simulate(one.scenario, *one.path), b = simulate(three.scenario, *three.path);
  ASSERT_EQ(b.metrics.iterations.size(), 3u);
  for (const auto& p : b.metrics.iterations) EXPECT_EQ(p.contour.ise, a.metrics.contour.ise);
  EXPECT_EQ(a.trace.epsReal, b.trace.epsReal);
  EXPECT_EQ(a.metrics.samples, b.metrics.samples);
  EXPECT_EQ(a.metrics.duration, b.metrics.duration);
}
