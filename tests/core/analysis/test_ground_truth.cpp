// Ground truth (issue 14): the shipped ballbar presets simulate a machine whose
// errors are known; each diagnosis must recover its own error within 10 % and read
// near zero when that error is not injected, alone and four at once.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "ballbar/circular_test.h"
#include "io/scenario_io.h"

using namespace cl;
using namespace cl::analysis;

namespace {

const std::string kDir = std::string(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios/ballbar/";

CircularTestResult runPreset(const std::string& name) {
  auto ls = io::readScenarioFile(kDir + name);
  const CircularTestSpec spec = circularTestSpec(ls.scenario);
  return runCircularTest(ls.scenario, spec);
}

double value(const CircularTestResult& r, const std::string& key) {
  const Diagnosis* d = r.report.find(key);
  EXPECT_NE(d, nullptr) << key;
  return d ? d->value : NAN;
}

// Near-zero bands of the errors that are not injected, in each one's unit.
const std::map<std::string, double> kZero = {
    {"backlash_x_um", 0.3},       {"backlash_y_um", 0.3},         {"servo_mismatch_ms", 0.05},
    {"squareness_um_per_m", 3.0}, {"scale_mismatch_ppm", 4.0},    {"cyclic_x_um", 0.15},
    {"cyclic_y_um", 0.15},        {"lateral_play_x_um", 0.3},     {"lateral_play_y_um", 0.3},
};

void expectOthersZero(const CircularTestResult& r, const std::vector<std::string>& injected) {
  for (const auto& [key, band] : kZero) {
    if (std::find(injected.begin(), injected.end(), key) != injected.end()) continue;
    EXPECT_LT(std::fabs(value(r, key)), band) << key << " should read near zero";
  }
}

// Within 10 % of the truth, or 1 um for a value in um.
void expectTruth(const CircularTestResult& r, const std::string& key, double truth) {
  const Diagnosis* d = r.report.find(key);
  ASSERT_NE(d, nullptr) << key;
  double tol = 0.1 * std::fabs(truth);
  if (d->unit == "um") tol = std::max(tol, 1.0);
  EXPECT_NEAR(d->value, truth, tol) << key;
}

// X lags Y by 1/Kv_x - 1/Kv_y (K_v = kp K: 30 and 32.4 1/s).
constexpr double kServoTruthMs = 1000 * (1.0 / 30 - 1.0 / 32.4);

}  // namespace

TEST(BallbarGroundTruth, CleanMachineReadsZero) {
  const CircularTestResult r = runPreset("clean.json");
  ASSERT_EQ(r.report.runs.size(), 2u);
  expectOthersZero(r, {});
  EXPECT_FALSE(r.report.fit.poor);
  EXPECT_LT(r.report.Gb * 1000, 0.5);
  for (const auto& f : r.report.runs) EXPECT_NEAR(f.coverageDeg, 360, 0.1);
}

TEST(BallbarGroundTruth, BacklashOnXWithTheMotorEncoder) {
  const CircularTestResult r = runPreset("backlash_x.json");
  expectTruth(r, "backlash_x_um", 6.0);
  EXPECT_NEAR(value(r, "backlash_x_um"), 6.0, 0.6);
  expectOthersZero(r, {"backlash_x_um"});
}

TEST(BallbarGroundTruth, BacklashWithTheTableScaleIsASpikeNotAStep) {
  // The same 6 um, loop closed on the table: the loop takes the gap up, what is left
  // is a lost-motion spike after each X reversal.
  auto ls = io::readScenarioFile(kDir + "backlash_x.json");
  ls.scenario.axes[0].imperfections.setText("feedback", "table");
  const CircularTestResult r = runCircularTest(ls.scenario, circularTestSpec(ls.scenario));
  EXPECT_LT(std::fabs(value(r, "backlash_x_um")), 1.5);
  EXPECT_GT(value(r, "reversal_spike_x_um"), 1.0);
  EXPECT_LT(value(r, "reversal_spike_y_um"), 0.3);
}

TEST(BallbarGroundTruth, ServoMismatch) {
  const CircularTestResult r = runPreset("servo_mismatch.json");
  expectTruth(r, "servo_mismatch_ms", kServoTruthMs);
  expectOthersZero(r, {"servo_mismatch_ms"});
}

TEST(BallbarGroundTruth, Squareness) {
  const CircularTestResult r = runPreset("squareness.json");
  expectTruth(r, "squareness_um_per_m", 30);
  expectOthersZero(r, {"squareness_um_per_m"});
}

TEST(BallbarGroundTruth, ScaleOnY) {
  const CircularTestResult r = runPreset("scale_y.json");
  expectTruth(r, "scale_mismatch_ppm", -40);  // s_x - s_y
  expectOthersZero(r, {"scale_mismatch_ppm"});
}

TEST(BallbarGroundTruth, CyclicErrorOnX) {
  const CircularTestResult r = runPreset("cyclic_x.json");
  expectTruth(r, "cyclic_x_um", 1.5);
  EXPECT_NEAR(value(r, "cyclic_x_um"), 1.5, 0.15);
  EXPECT_NEAR(value(r, "cyclic_x_period_mm"), 4.0, 0.04);
  expectOthersZero(r, {"cyclic_x_um"});
}

TEST(BallbarGroundTruth, FrictionGivesReversalSpikesOnBothAxes) {
  const CircularTestResult r = runPreset("reversal_spikes.json");
  EXPECT_GT(value(r, "reversal_spike_x_um"), 1.0);
  EXPECT_GT(value(r, "reversal_spike_y_um"), 1.0);
  EXPECT_LT(std::fabs(value(r, "servo_mismatch_ms")), 0.05);
}

TEST(BallbarGroundTruth, FourAtOnceAreSeparated) {
  const CircularTestResult r = runPreset("combined.json");
  EXPECT_NEAR(value(r, "backlash_x_um"), 6.0, 0.6);
  expectTruth(r, "servo_mismatch_ms", kServoTruthMs);
  expectTruth(r, "squareness_um_per_m", 30);
  expectTruth(r, "scale_mismatch_ppm", -40);
  expectOthersZero(r, {"backlash_x_um", "servo_mismatch_ms", "squareness_um_per_m", "scale_mismatch_ppm"});
  EXPECT_FALSE(r.report.fit.poor) << r.report.fit.note;
  // The ranking puts the two large terms (servo 6.2 um, backlash 6 um of dr) first.
  const auto ranked = r.report.ranked();
  ASSERT_GE(ranked.size(), 2u);
  EXPECT_TRUE((ranked[0]->key == "servo_mismatch_ms" && ranked[1]->key == "backlash_x_um") ||
              (ranked[1]->key == "servo_mismatch_ms" && ranked[0]->key == "backlash_x_um"));
}

TEST(BallbarGroundTruth, MachineErrorsMoveTheActualPositionOnly) {
  // A stage of its own after the loop: the encoders (trace meas) do not see it, the
  // actual positions and the exact contour error do. With 100 ppm on both axes a
  // circle about the origin grows by 100e-6 R.
  auto ls = io::readScenarioFile(kDir + "clean.json");
  Scenario s = ls.scenario;
  const CircularTestSpec spec = circularTestSpec(s);
  auto arc = circularTestArc(spec, 1);
  SimResult plain = simulate(s, *arc);
  s.machine.scalePpm[0] = s.machine.scalePpm[1] = 100;
  SimResult scaled = simulate(s, *arc);
  ASSERT_EQ(plain.trace.size(), scaled.trace.size());
  const std::size_t k = plain.trace.size() / 2;
  EXPECT_EQ(plain.trace.meas[0][k], scaled.trace.meas[0][k]);
  EXPECT_NEAR(scaled.trace.pos[0][k], plain.trace.pos[0][k] * (1 + 100e-6), 1e-12);
  const double r0 = std::hypot(plain.trace.pos[0][k], plain.trace.pos[1][k]);
  const double r1 = std::hypot(scaled.trace.pos[0][k], scaled.trace.pos[1][k]);
  EXPECT_NEAR(r1 - r0, 100e-6 * r0, 1e-12);
  // epsReal is the exact distance to the circle of radius 50.
  EXPECT_NEAR(scaled.trace.epsReal[k], std::fabs(r1 - 50), 1e-9);
}

TEST(BallbarGroundTruth, MachineBlockRoundTripsAndIsLocated) {
  auto ls = io::readScenarioFile(kDir + "combined.json");
  const std::string text = io::writeScenario(ls.scenario);
  auto back = io::readScenarioText(text, "back.json");
  EXPECT_EQ(back.scenario.machine.squarenessUmPerM, 30);
  EXPECT_EQ(back.scenario.machine.scalePpm[1], 40);
  EXPECT_EQ(back.scenario.axes[0].imperfections.text("feedback"), "motor");
  try {
    io::readScenarioText(R"({"path": {"type": "circle", "center": [0, 0], "radius": 5},
  "feed": {"rate_mm_s": 5}, "axes": {"x": {"plant": {"type": "type1"}}, "y": {"plant": {"type": "type1"}}},
  "machine": {"scale_ppm": {"w": 3}}})",
                         "m.json");
    FAIL() << "unknown axis accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.formatted()).find("m.json:3:29:"), std::string::npos) << e.formatted();
    EXPECT_NE(std::string(e.what()).find("w"), std::string::npos);
  }
}

TEST(BallbarGroundTruth, PathsThatAreNotACircularTest) {
  auto make = [](const std::string& path) {
    return io::readScenarioText(R"({"path": )" + path + R"(, "feed": {"rate_mm_s": 5},
  "axes": {"x": {"plant": {"type": "type1"}}, "y": {"plant": {"type": "type1"}}}})",
                                "p.json");
  };
  auto line = make(R"({"type": "line", "from": [0, 0], "to": [1, 1]})");
  EXPECT_THROW(circularTestSpec(line.scenario), InputError);
  auto arc = make(R"({"type": "arc", "center": [0, 0], "radius": 5, "start_deg": 0, "end_deg": 270})");
  EXPECT_THROW(circularTestSpec(arc.scenario), InputError);
  auto circle = make(R"({"type": "circle", "center": [0, 0], "radius": 5})");
  EXPECT_EQ(circularTestSpec(circle.scenario).directions.size(), 1u);
  EXPECT_THROW(make(R"({"type": "circular_test", "center": [0, 0], "radius": 0})"), InputError);
  EXPECT_THROW(make(R"({"type": "circular_test", "center": [0, 0], "radius": 5, "directions": ["cw", "cw"]})"),
               InputError);
  // A YZ test needs a z axis (the reader or the test says so, located).
  EXPECT_THROW(circularTestSpec(make(R"({"type": "circular_test", "center": [0, 0, 0], "radius": 5, "plane": "YZ"})")
                                    .scenario),
               InputError);
}
