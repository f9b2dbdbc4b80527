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
  // And the paper's order of Table 4, in both columns: proposed < Koren < Chuang < Srinivasan.
  Json m = test::runPreset("seed001_table4_parabola_estimators_calibrated.json");
  for (const char* w : {"peak_diff_mm", "ise_diff_mm2"}) {
    auto e = [&](const char* model) { return test::metric(m, std::string("estimators.") + model + "." + w); };
    EXPECT_LT(e("knot_point"), e("circle")) << w;
    EXPECT_LT(e("circle"), e("velocity")) << w;
    EXPECT_LT(e("velocity"), e("tangent")) << w;
  }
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

namespace {

// Seed 000's PID rows (Tables 2-3) with the friction of Table 1 (f_c, f_s) scaled by x.
study::CalibrationSpec seed000FrictionSpec() {
  study::CalibrationSpec spec;
  for (const char* n : {"seed000_table2_line_pid.json", "seed000_table3_circle_pid.json"}) {
    io::LoadedScenario ls = io::readScenarioFile(test::paperFile(n));
    study::CalibrationCase c{n, ls.scenario, ls.path, {}};
    for (const char* key : {"contour_error.peak_mm", "contour_error.ise_mm2"})
      c.targets.emplace_back(key, ls.scenario.paper["values"][key].get<double>());
    spec.cases.push_back(c);
  }
  spec.apply = [](Scenario& s, double x) {
    study::scaleAxisPlants("coulomb_n")(s, x);
    study::scaleAxisPlants("static_n")(s, x);
  };
  spec.lo = 1e-4;
  spec.hi = 1.0;
  return spec;
}

}  // namespace

TEST(Calibration, Seed000NoFrictionReadingReproducesTheCirclePidRow) {
  // Fitting the friction's scale to the four PID numbers of Tables 2-3: the optimum
  // (k_f = 0.08) is not identified (ln s.e. > 1: any friction below a tenth of Table 1's
  // fits as well) and leaves the circle's peak 4.2 times the paper's, the line's ISE
  // a fifth of it.
  study::CalibrationSpec spec = seed000FrictionSpec();
  study::CalibrationResult r = study::calibrate(spec);
  const double literal = study::calibrationCost(spec, study::evaluateCalibration(spec, 1.0));
  EXPECT_LT(r.value, 0.2);
  EXPECT_GT(r.logStdError, 1.0);
  EXPECT_LT(r.cost, literal / 3);  // literal 15.4, fitted 4.37
  EXPECT_GT(r.cost, 3.0);
  for (double x : {1e-4, 1e-2, 0.1, r.value}) {
    const auto o = study::evaluateCalibration(spec, x);
    const double circlePeak = o[1][0] / spec.cases[1].targets[0].second;
    const double linePeak = o[0][0] / spec.cases[0].targets[0].second;
    EXPECT_GT(circlePeak, 3.5) << x;
    EXPECT_LT(circlePeak, 5.0) << x;
    EXPECT_GT(linePeak, 1.0) << x;  // 1.1-1.17: the line's PID peak is reproduced
    EXPECT_LT(linePeak, 1.25) << x;
  }
}

TEST(Calibration, Seed000PaperEtaDoesNotLearnEvenWithoutFriction) {
  // Friction read as gram-force (x 0.0098, practically none): the PID rows come closest
  // to the paper, and eta = 0.05 still makes 10 passes worse than the PID alone, as the
  // Routh bound of docs/neuro.md (which friction does not enter) says.
  for (const char* path : {"line", "circle"}) {
    const std::string base = std::string("seed000_table") + (path == std::string("line") ? "2_line" : "3_circle");
    auto load = [&](const std::string& name) {
      io::LoadedScenario ls = io::readScenarioFile(test::paperFile(name));
      study::scaleAxisPlants("coulomb_n")(ls.scenario, 0.00980665);
      study::scaleAxisPlants("static_n")(ls.scenario, 0.00980665);
      return ls;
    };
    SimOptions opt;
    opt.recordTrace = false;
    io::LoadedScenario pid = load(base + "_pid.json");
    const Metrics pidRun = simulate(pid.scenario, *pid.path, opt).metrics;
    const double pidIse = pidRun.contour.ise;
    io::LoadedScenario nn = load(base + "_nn10.json");
    nn.scenario.contourController.values.set("eta", 0.05);
    // The first pass oscillates: peak 5.2 mm (line), 13.3 mm (circle) against the
    // PID's 0.11 / 0.30.
    Scenario first = nn.scenario;
    first.sim.set("iterations", 1);
    EXPECT_GT(simulate(first, *nn.path, opt).metrics.contour.peak, 10.0 * pidRun.contour.peak) << path;
    const double paperEta = simulate(nn.scenario, *nn.path, opt).metrics.contour.ise;
    EXPECT_GT(paperEta, 3.0 * pidIse) << path;  // line 9.4 vs 0.66, circle 125 vs 15.2
    nn.scenario.contourController.values.set("eta", 0.001);
    const double oursEta = simulate(nn.scenario, *nn.path, opt).metrics.contour.ise;
    EXPECT_LT(oursEta, paperEta / 3.0) << path;
  }
}
