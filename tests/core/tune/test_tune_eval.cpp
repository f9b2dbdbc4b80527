// Evaluations: the same figures as a direct run, failing runs penalised, results
// independent of the number of threads, deterministic with the seed.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/simulation.h"
#include "tune/evaluate.h"
#include "tune/optimise.h"
#include "tune/tune.h"
#include "tune/tune_report.h"
#include "tune_test_util.h"

namespace cl::tune {
namespace {

using testing::circleTune;
using testing::writeTune;

const char* kTwoGains = R"([{"key": "axes.x.controller.kp", "min": 1, "max": 10000, "log": true},
                            {"key": "contour.controller.gain", "min": 1, "max": 200, "log": true}])";

TEST(TuneEval, AnEvaluationGivesTheFiguresOfADirectRun) {
  const TuneSpec spec = readTuneFile(writeTune("direct", circleTune(kTwoGains)));
  Evaluator ev(spec, 1);
  const Evaluation e = ev.evaluate({7.5, 33.0});
  ASSERT_FALSE(e.failed);
  Scenario s = spec.scenarios[0].loaded.scenario;
  s.axes[0].controller.values.set("kp", 7.5);
  s.contourController.values.set("gain", 33.0);
  const SimResult r = simulate(s, *spec.scenarios[0].loaded.path);
  EXPECT_EQ(e.objective, r.metrics.contour.peak);  // bit for bit: metrics-only runs are the same run
  EXPECT_EQ(e.sum.ise, r.metrics.contour.ise);
  // As written: the preset's own gains.
  const Evaluation w = ev.evaluateAsWritten();
  EXPECT_EQ(w.objective, simulate(spec.scenarios[0].loaded.scenario, *spec.scenarios[0].loaded.path).metrics.contour.peak);
  // And the earlier evaluation again (the worker's scenario copy is reset).
  EXPECT_EQ(ev.evaluate({7.5, 33.0}).objective, e.objective);
}

TEST(TuneEval, AnUnstableTrialIsAPenalisedEvaluation) {
  const TuneSpec spec = readTuneFile(writeTune("unstable", circleTune(kTwoGains)));
  Evaluator ev(spec, 1);
  ev.setPenaltyBase(0.25);
  // kp K = 1e5 1/s with T = 1 ms: far beyond the discrete loop's stability limit.
  const Evaluation e = ev.evaluate({10000, 20});
  EXPECT_TRUE(e.failed);
  EXPECT_FALSE(e.feasible);
  EXPECT_EQ(e.scenarios[0].status, "unstable");
  // Between 10 and 20 times the base: less the further the run got before diverging.
  EXPECT_GT(e.objective, 2.5);
  EXPECT_LE(e.objective, 5.0);
  const double t = e.scenarios[0].failTime;
  EXPECT_GT(t, 0.0);
  EXPECT_DOUBLE_EQ(e.objective, 2.5 * (2.0 - t / (spec.scenarios[0].loaded.path->length() / 62.0)));
}

TEST(TuneEval, TheResultDoesNotDependOnTheThreads) {
  const std::string set = "\"" + testing::paperScenario("seed001_table5_circle_ccc.json") + "\", \"" +
                          testing::paperScenario("seed001_fig11_line_ccc.json") + "\"";
  const std::string text = "{\"scenarios\": [" + set + R"(],
      "variables": [{"key": "axes.x.controller.kp", "min": 1, "max": 30, "log": true},
                    {"key": "contour.controller.gain", "min": 1, "max": 100, "log": true}],
      "objective": "rms", "algorithm": "crs2", "max_evaluations": 40, "seed": 7, "starts": 2})";
  const TuneSpec spec = readTuneFile(writeTune("threads", text));
  TuneOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const TuneResult a = runTune(spec, one), b = runTune(spec, two);
  EXPECT_EQ(a.evaluations, 40);
  EXPECT_EQ(historyCsv(spec, a), historyCsv(spec, b));
  EXPECT_EQ(resultJson(spec, a), resultJson(spec, b));
  // One start on its own gives the same rows as in the two-start run.
  TuneSpec single = spec;
  single.starts = 1;
  single.maxEvaluations = 20;
  const TuneResult c = runTune(single, two);
  ASSERT_EQ(c.history.size(), 20u);
  for (std::size_t i = 0; i < c.history.size(); ++i) EXPECT_EQ(c.history[i].values, a.history[i].values) << i;
}

TEST(TuneEval, TheSeedMakesAGlobalSearchRepeatable) {
  const std::string text = circleTune(kTwoGains, R"(, "algorithm": "isres", "max_evaluations": 30, "seed": 11)");
  TuneSpec spec = readTuneFile(writeTune("seed", text));
  const TuneResult a = runTune(spec), b = runTune(spec);
  EXPECT_EQ(historyCsv(spec, a), historyCsv(spec, b));
  spec.seed = 12;
  EXPECT_NE(historyCsv(spec, runTune(spec)), historyCsv(spec, a));
}

TEST(TuneEval, LogVariablesAreSearchedInLogSpace) {
  // Nelder-Mead's first steps are 10 % of the range in the optimiser's coordinates:
  // a factor 10^(0.1 * log10(20000)) on kp, not 2000 added to it.
  const TuneSpec spec =
      readTuneFile(writeTune("logspace", circleTune(kTwoGains, R"(, "algorithm": "neldermead", "max_evaluations": 3)")));
  const TuneResult r = runTune(spec);
  ASSERT_EQ(r.history.size(), 3u);
  EXPECT_DOUBLE_EQ(r.history[0].values[0], 5.0);
  EXPECT_NEAR(r.history[1].values[0] / 5.0, std::pow(10.0, 0.1 * std::log10(10000.0)), 1e-9);
}

TEST(TuneEval, AConstraintNoPointMeetsGivesTheLeastInfeasiblePoint) {
  const TuneSpec spec = readTuneFile(writeTune(
      "infeasible", circleTune(kTwoGains, R"(, "constraints": {"phase_margin_deg": 179}, "max_evaluations": 25)")));
  const TuneResult r = runTune(spec);
  EXPECT_FALSE(r.feasible);
  const Json j = resultJson(spec, r);
  EXPECT_FALSE(j["feasible"].get<bool>());
  // The reported point is the one with the smallest violation of all evaluated.
  double least = 1e300;
  for (const auto& h : r.history)
    if (h.status == "ok") least = std::min(least, h.violations[0]);
  EXPECT_DOUBLE_EQ(r.best.violations[0], least);
}

TEST(TuneEval, AnUnstableStartIsTunedToAStableLoop) {
  TuneSpec spec = readTuneFile(writeTune("unstable_start", circleTune(kTwoGains, R"(, "max_evaluations": 40)")));
  // Written with kp K = 1e5 1/s: the set as written diverges.
  spec.scenarios[0].loaded.scenario.axes[0].controller.values.set("kp", 10000.0);
  const TuneResult r = runTune(spec);
  EXPECT_TRUE(r.before.failed);
  EXPECT_EQ(r.before.scenarios[0].status, "unstable");
  EXPECT_GT(r.before.objective, 10.0);  // the penalty with J0 = 1
  EXPECT_LE(r.before.objective, 20.0);
  EXPECT_EQ(r.history.front().status, "unstable");
  ASSERT_FALSE(r.best.failed);
  EXPECT_LT(r.best.objective, 1.0);
}

TEST(TuneEval, TheEffortConstraintKeepsEveryAxisBelowItsLimit) {
  // As written the y drive peaks at 9.67 input units (x 6.75): over a limit of 8.
  const TuneSpec spec = readTuneFile(writeTune(
      "effort", circleTune(R"([{"key": "axes.y.controller.kp", "min": 1, "max": 20, "log": true},
                               {"key": "contour.controller.gain", "min": 1, "max": 200, "log": true}])",
                           R"(, "constraints": {"effort_peak": 8}, "max_evaluations": 40)")));
  const TuneResult r = runTune(spec);
  ASSERT_EQ(r.before.violations.size(), 1u);
  EXPECT_NEAR(r.before.violations[0], r.before.scenarios[0].effortPeak[1] / 8.0 - 1.0, 1e-15);
  EXPECT_GT(r.before.violations[0], 0.0);
  ASSERT_TRUE(r.feasible);
  for (int a = 0; a < 2; ++a) EXPECT_LE(r.best.scenarios[0].effortPeak[a], 8.0) << a;
  // The limit is a real trade: the tuned peak error is not the unconstrained one's.
  TuneSpec free = spec;
  free.constraints = {};
  EXPECT_LT(runTune(free).best.objective, r.best.objective);
}

}  // namespace
}  // namespace cl::tune
