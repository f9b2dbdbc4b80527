// Calibrating seed 001's unstated drive gain (issue 12 item 6, docs/reproduction.md
// "Calibrating seed 001's drive gain"): fitted to Table 3's four E_peak values only,
// then used unchanged to predict the other tables.
#include <gtest/gtest.h>

#include <cmath>

#include "papers_fixtures.h"
#include "study/calibrate.h"

using namespace cl;

namespace {

study::CalibrationSpec table3Spec() {
  io::LoadedScenario ls = io::readScenarioFile(test::paperFile("seed001_table3_circle_estimators.json"));
  study::CalibrationCase c{"table 3", ls.scenario, ls.path, {}};
  for (const char* m : {"tangent", "circle", "velocity", "knot_point"}) {
    const std::string key = std::string("estimators.") + m + ".peak_diff_mm";
    c.targets.emplace_back(key, ls.scenario.paper["values"][key].get<double>());
  }
  study::CalibrationSpec spec;
  spec.cases.push_back(c);
  spec.apply = study::scaleAxisPlants("gain_per_s");
  spec.lo = 0.5;
  spec.hi = 20.0;
  return spec;
}

}  // namespace

// The fitted value shipped in the *_calibrated presets (and docs/reproduction.md).
constexpr double kShippedDriveGain = 10.8;

static std::vector<double> peakRatios(const char* preset) {
  Json m = test::runPreset(preset);
  std::vector<double> r;
  for (const char* e : {"tangent", "circle", "velocity", "knot_point"}) {
    const std::string key = std::string("estimators.") + e + ".peak_diff_mm";
    r.push_back(test::metric(m, key) / m["paper"]["values"][key].get<double>());
  }
  return r;
}

TEST(Calibration, Seed001DriveGainFromTableThree) {
  study::CalibrationSpec spec = table3Spec();
  study::CalibrationResult r = study::calibrate(spec);
  // Brent's minimum of the log-ratio cost, k_a = 10.79 (ln standard error 0.31:
  // the four numbers pin k_a only to a factor of about 1.4).
  EXPECT_NEAR(r.value, kShippedDriveGain, 0.02 * kShippedDriveGain);
  EXPECT_GT(r.logStdError, 0.1);
  EXPECT_LT(r.logStdError, 0.6);
  EXPECT_LT(r.evaluations, 80);
  // The fit is 30 times better than the literal reading (cost 36.0 at k_a = 1).
  const double literal = study::calibrationCost(spec, study::evaluateCalibration(spec, 1.0));
  EXPECT_GT(literal, 30.0);
  EXPECT_LT(r.cost, 1.2);
  EXPECT_LT(r.cost, literal / 30);
  // A minimum: the cost is higher on either side (a factor 1.5 away).
  EXPECT_GT(study::calibrationCost(spec, study::evaluateCalibration(spec, r.value * 1.5)), r.cost);
  EXPECT_GT(study::calibrationCost(spec, study::evaluateCalibration(spec, r.value / 1.5)), r.cost);
}

TEST(Calibration, CalibratedPresetsAreTheLiteralOnesWithTheFittedGain) {
  for (const char* n : {"seed001_table3_circle_estimators", "seed001_table4_parabola_estimators", "seed001_table5_circle_ccc",
                        "seed001_table6_parabola_ccc", "seed001_table7_involute_ccc", "seed001_fig11_line_ccc"}) {
    const Scenario lit = io::readScenarioFile(test::paperFile(std::string(n) + ".json")).scenario;
    const Scenario cal = io::readScenarioFile(test::paperFile(std::string(n) + "_calibrated.json")).scenario;
    ASSERT_EQ(lit.axes.size(), cal.axes.size()) << n;
    for (std::size_t a = 0; a < lit.axes.size(); ++a) {
      Scenario scaled = lit;
      study::scaleAxisPlants("gain_per_s")(scaled, kShippedDriveGain);
      EXPECT_NEAR(cal.axes[a].plant.values.get("gain_per_s"), scaled.axes[a].plant.values.get("gain_per_s"), 1e-9) << n;
      ParamValues p = cal.axes[a].plant.values;
      p.set("gain_per_s", lit.axes[a].plant.values.get("gain_per_s"));
      EXPECT_EQ(p, lit.axes[a].plant.values) << n;
      EXPECT_EQ(cal.axes[a].controller, lit.axes[a].controller) << n;
    }
    EXPECT_EQ(cal.path, lit.path) << n;
    EXPECT_EQ(cal.feed, lit.feed) << n;
    EXPECT_EQ(cal.disturbance, lit.disturbance) << n;
    EXPECT_EQ(cal.estimator, lit.estimator) << n;
    EXPECT_EQ(cal.paper.value("values", Json()), lit.paper.value("values", Json())) << n;
    EXPECT_EQ(cal.paper.value("source", ""), lit.paper.value("source", "")) << n;
    // The cross-coupling gain keeps the literal contour loop's G K_p K: G / k_a.
    EXPECT_EQ(cal.contourController.type, lit.contourController.type) << n;
    if (lit.contourController.type == "ccc") {
      EXPECT_NEAR(cal.contourController.values.get("gain") * kShippedDriveGain, lit.contourController.values.get("gain"),
                  1e-3 * lit.contourController.values.get("gain")) << n;
    }
  }
}

TEST(Calibration, CalibratedTableThreeWithinAFactorOfThree) {
  // Literal reading: 26, 33, 37 and 0.76 (tangent, Koren, Chuang, knot point).
  const std::vector<double> lit = peakRatios("seed001_table3_circle_estimators.json");
  const std::vector<double> cal = peakRatios("seed001_table3_circle_estimators_calibrated.json");
  EXPECT_GT(lit[0], 20.0);
  for (std::size_t i = 0; i < cal.size(); ++i) {
    EXPECT_GT(cal[i], 1.0 / 3) << i;
    EXPECT_LT(cal[i], 3.0) << i;
  }
  // The knot-point model's error is the chord's sagitta whatever the gain.
  EXPECT_NEAR(cal[3], lit[3], 1e-3 * lit[3]);
}

TEST(Calibration, PredictsTableFourWithinAFactorOfFour) {
  // Not fitted to: the parabola's E_peak, literal ratios 7.1, 22, 30, 1.4; calibrated
  // 1.55, 2.24, 3.88, 1.43.
  const std::vector<double> lit = peakRatios("seed001_table4_parabola_estimators.json");
  const std::vector<double> cal = peakRatios("seed001_table4_parabola_estimators_calibrated.json");
  for (std::size_t i = 0; i < cal.size(); ++i) {
    EXPECT_GT(cal[i], 1.0 / 4) << i;
    EXPECT_LT(cal[i], 4.0) << i;
    EXPECT_LE(cal[i], lit[i] * 1.01) << i;
  }
  EXPECT_GT(lit[2], 20.0);
}

TEST(Calibration, LiteralCrossCouplingGainDivergesWithTheCalibratedAxes) {
  // G = 20 was chosen for the literal axes; on axes 10.8 times faster the contour
  // loop's gain G K_p K is beyond what T = 1 ms sustains.
  io::LoadedScenario ls = io::readScenarioFile(test::paperFile("seed001_table5_circle_ccc_calibrated.json"));
  SimOptions opt;
  opt.recordTrace = false;
  EXPECT_NO_THROW(simulate(ls.scenario, *ls.path, opt));
  ls.scenario.contourController.values.set("gain", 20.0);
  EXPECT_THROW(simulate(ls.scenario, *ls.path, opt), UnstableError);
}

TEST(Calibration, RefusesAnEmptySpecOrBadBounds) {
  study::CalibrationSpec spec = table3Spec();
  spec.lo = 2.0;
  spec.hi = 1.0;
  EXPECT_THROW(study::calibrate(spec), InputError);
  spec = table3Spec();
  spec.cases[0].targets.clear();
  EXPECT_THROW(study::calibrate(spec), InputError);
}

TEST(Calibration, CalibratedStudiesExpand) {
  const std::vector<std::pair<std::string, std::size_t>> expect = {
      {"seed001_tables3-4_calibrated.study.json", 2 * 6},
      {"seed001_tables5-7_calibrated.study.json", 3 * 6},
      {"seed001_tables5-7_gain_sweep_calibrated.study.json", 3 * 6 * 6},
      {"seed001_fig11_calibrated.study.json", 4 * 8}};
  for (const auto& [name, cases] : expect) {
    study::StudySpec spec = study::readStudyFile(test::paperFile(name));
    EXPECT_EQ(spec.cases.size(), cases) << name;
    EXPECT_NE(spec.name.find("calibrated"), std::string::npos) << name;
  }
}
