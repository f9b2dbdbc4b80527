// Issue 13 item 7: the optimiser on the papers' presets, with small budgets.
#include <gtest/gtest.h>

#include "frequency/loop.h"
#include "io/scenario_io.h"
#include "sim/simulation.h"
#include "tune/optimise.h"
#include "tune/tune.h"
#include "tune/tune_report.h"
#include "tune_test_util.h"

namespace cl::tune {
namespace {

using testing::circleTune;
using testing::writeTune;

const char* kPdAndCcc = R"([
  {"key": "axes.x.controller.kp", "min": 1, "max": 50, "log": true},
  {"key": "axes.x.controller.kd", "min": 0.001, "max": 1, "log": true},
  {"key": "axes.y.controller.kp", "min": 1, "max": 50, "log": true},
  {"key": "axes.y.controller.kd", "min": 0.001, "max": 1, "log": true},
  {"key": "contour.controller.gain", "min": 1, "max": 200, "log": true}])";

// The tuned scenario as `run` would read it back from tuned.json.
io::LoadedScenario tunedBack(const TuneSpec& spec, const TuneResult& r) {
  return io::readScenarioText(tunedScenarioText(spec, r), spec.scenarios[0].file);
}

TEST(TuneAcceptance, Seed001Table5CircleAThirdOfThePresetsPeakWith45DegreesOfPhaseMargin) {
  const TuneSpec spec = readTuneFile(writeTune(
      "table5", circleTune(kPdAndCcc, R"(, "constraints": {"phase_margin_deg": 45}, "algorithm": "cobyla",
                                         "max_evaluations": 120)")));
  const TuneResult r = runTune(spec);
  ASSERT_FALSE(r.before.failed);
  EXPECT_TRUE(r.feasible);
  EXPECT_LE(r.best.objective, r.before.objective / 3.0)
      << "before " << r.before.objective << " after " << r.best.objective;
  // Independently of the optimiser's bookkeeping: the tuned scenario read back, its
  // margins from the frequency analysis and its peak from a plain run.
  const io::LoadedScenario back = tunedBack(spec, r);
  for (const auto& [axis, m] : freq::axisMargins(back.scenario)) {
    EXPECT_GE(m.phase_margin_deg, 45.0) << axis;
    EXPECT_TRUE(m.stable) << axis;
  }
  EXPECT_DOUBLE_EQ(simulate(back.scenario, *back.path).metrics.contour.peak, r.best.objective);
}

TEST(TuneAcceptance, Seed002BezierTunedCecGainsBeatThePapers) {
  const std::string text = "{\"scenarios\": [\"" + testing::paperScenario("seed002_table3_cec.json") + R"("],
    "variables": [{"key": "contour.controller.kp", "min": 0.5, "max": 100, "log": true},
                  {"key": "contour.controller.ki", "min": 1, "max": 1000, "log": true},
                  {"key": "contour.controller.kd", "min": 0.01, "max": 5, "log": true}],
    "objective": "peak", "algorithm": "bobyqa", "max_evaluations": 60})";
  const TuneSpec spec = readTuneFile(writeTune("bezier", text));
  const TuneResult r = runTune(spec);
  // The paper's gains 7 / 50 / 0.5 are the preset's.
  const Scenario& paper = spec.scenarios[0].loaded.scenario;
  EXPECT_DOUBLE_EQ(paper.contourController.values.get("kp"), 7.0);
  EXPECT_DOUBLE_EQ(paper.contourController.values.get("ki"), 50.0);
  EXPECT_DOUBLE_EQ(paper.contourController.values.get("kd"), 0.5);
  EXPECT_LT(r.best.objective, 0.9 * r.before.objective)
      << "before " << r.before.objective << " after " << r.best.objective;
  EXPECT_LT(r.best.sum.rms, r.before.sum.rms);
}

TEST(TuneAcceptance, MatchedAxesBringTheVelocityGainsWithinOnePercent) {
  // seed 001 Table 2: K 10.0 / 11.5 1/s with kp 5 / 5, so K_v 50 / 57.5 (15 % apart).
  const TuneSpec spec = readTuneFile(writeTune(
      "match", circleTune(R"([{"key": "axes.x.controller.kp", "min": 1, "max": 50, "log": true},
                              {"key": "axes.y.controller.kp", "min": 1, "max": 50, "log": true}])",
                          R"(, "constraints": {"match_axes": true}, "max_evaluations": 80)")));
  const TuneResult r = runTune(spec);
  ASSERT_TRUE(r.feasible);
  const auto m = freq::axisMargins(tunedBack(spec, r).scenario);
  ASSERT_EQ(m.size(), 2u);
  const double kx = m[0].second.kv_per_s, ky = m[1].second.kv_per_s;
  EXPECT_NEAR(kx, r.best.values[0] * 10.0, 1e-6 * kx);  // K_v = kp K (seed 001 eq 2)
  EXPECT_LE(std::abs(kx - ky) / std::min(kx, ky), 0.01 + 1e-12) << kx << " " << ky;
  const auto before = freq::axisMargins(spec.scenarios[0].loaded.scenario);
  EXPECT_NEAR(before[1].second.kv_per_s / before[0].second.kv_per_s, 1.15, 1e-9);
  EXPECT_LT(r.best.objective, r.before.objective);
}

}  // namespace
}  // namespace cl::tune
