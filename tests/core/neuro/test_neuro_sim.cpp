// The neuro-contouring controller in the simulation loop: frozen it is the PID
// loop bit for bit; on the seed 000 presets the error falls from pass to pass
// (Tables 2-3); runs are reproducible; a saved net continues exactly where the
// run left off; the safety stop names pass and time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <regex>

#include "control/neuro/neuro_weights.h"
#include "neuro_fixtures.h"
#include "util/error.h"

using namespace cl;

namespace {

void expectSameRun(const SimResult& a, const SimResult& b) {
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t k = 0; k < a.trace.size(); ++k)
    for (int ax = 0; ax < a.trace.naxes; ++ax) {
      ASSERT_EQ(a.trace.pos[ax][k], b.trace.pos[ax][k]) << "axis " << ax << " k = " << k;
      ASSERT_EQ(a.trace.u[ax][k], b.trace.u[ax][k]) << "axis " << ax << " k = " << k;
    }
  EXPECT_EQ(a.metrics.contour.ise, b.metrics.contour.ise);
}

}  // namespace

TEST(NeuroSim, FrozenNetIsThePidLoopBitForBit) {
  for (const char* path : {test::kCircle10, test::kLine45}) {
    const double feed = path == test::kCircle10 ? 250.0 / 3.0 : 45.0;
    auto pid = test::run(test::neuroScenario(path, feed, ""));
    auto frozen = test::run(test::neuroScenario(path, feed, test::neuro(R"("eta": 0)")));
    expectSameRun(pid, frozen);
    // Still frozen over several passes.
    auto passes = test::run(test::neuroScenario(path, feed, test::neuro(R"("eta": 0)"), 3));
    expectSameRun(pid, passes);
    ASSERT_EQ(passes.metrics.iterations.size(), 3u);
    for (const auto& p : passes.metrics.iterations) EXPECT_EQ(p.contour.ise, pid.metrics.contour.ise);
  }
}

TEST(NeuroSim, LearningCurvesOfTablesTwoAndThreeFall) {
  // seed 000 Tables 2-3: ISE(PID) > ISE(10 passes) > ISE(50 passes), and so the peak.
  for (const char* name : {"seed000_table2_line", "seed000_table3_circle"}) {
    auto pid = test::run(test::preset(std::string(name) + "_pid.json"));
    auto nn = test::run(test::preset(std::string(name) + "_nn50.json"));
    const auto& it = nn.metrics.iterations;
    ASSERT_EQ(it.size(), 50u) << name;
    EXPECT_EQ(it[49].contour.ise, nn.metrics.contour.ise) << name;  // the trace is the last pass
    EXPECT_LT(it[9].contour.ise, pid.metrics.contour.ise) << name;
    EXPECT_LT(it[49].contour.ise, it[9].contour.ise) << name;
    EXPECT_LT(it[49].contour.peak, pid.metrics.contour.peak) << name;
    // By factors: the paper's ISE falls to 0.70 (line) and 0.42 (circle) of the PID's
    // after 10 passes and to 0.39 and 0.29 after 50 (Tables 2-3); ours to 0.38 / 0.64
    // and 0.28 / 0.075 (docs/reproduction.md). Asserted with a margin: 10 passes at
    // most 0.8 x the PID's, 50 passes at most half of it.
    const double pidIse = pid.metrics.contour.ise;
    std::cout << name << ": ISE 10 passes / PID = " << it[9].contour.ise / pidIse
              << ", 50 passes / PID = " << it[49].contour.ise / pidIse << "\n";
    EXPECT_LT(it[9].contour.ise, 0.8 * pidIse) << name;
    EXPECT_LT(it[49].contour.ise, 0.5 * pidIse) << name;
    // The 10-pass preset is the first 10 passes of the 50-pass one.
    auto nn10 = test::run(test::preset(std::string(name) + "_nn10.json"));
    ASSERT_EQ(nn10.metrics.iterations.size(), 10u);
    EXPECT_EQ(nn10.metrics.iterations[9].contour.ise, it[9].contour.ise) << name;
  }
}

TEST(NeuroSim, TrainedNetKeepsItsAdvantageUnderACuttingForce) {
  // seed 000 Fig. 8: the net of the 50 circle passes (shipped weights, named relative
  // to the preset's folder), then the circle with a cutting force it never saw (2 N
  // against the motion). Variants are read under the preset's own file name so the
  // relative weights file resolves as it does from the CLI.
  const std::string file = std::string(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios/papers/seed000_fig8_circle_cutting.json";
  std::ifstream in(file);
  ASSERT_TRUE(in);
  const Json preset = Json::parse(in);
  auto variant = [&](const Json* controller) {
    Json j = preset;
    if (controller) j["contour"]["controller"] = *controller;
    else j.erase("contour");
    return test::run(io::readScenarioText(j.dump(), file));
  };
  const Json learning = preset["contour"]["controller"];
  ASSERT_EQ(learning["weights_file"], "seed000_weights/table3_circle_nn50.json");
  // The preset as shipped runs from any working folder.
  EXPECT_NO_THROW(test::run(io::readScenarioFile(file)));
  Json frozen = learning;
  frozen["eta"] = 0;
  const SimResult pid = variant(nullptr), nn = variant(&learning), fixed = variant(&frozen);
  EXPECT_LT(nn.metrics.contour.ise, 0.2 * pid.metrics.contour.ise);
  EXPECT_LT(fixed.metrics.contour.ise, 0.2 * pid.metrics.contour.ise);
  EXPECT_LT(nn.metrics.contour.peak, 0.5 * pid.metrics.contour.peak);
  // The force is really there: the same frozen net without it does better.
  Json calm = preset;
  calm.erase("disturbance");
  calm["contour"]["controller"] = frozen;
  EXPECT_LT(test::run(io::readScenarioText(calm.dump(), file)).metrics.contour.ise, fixed.metrics.contour.ise);
}

TEST(NeuroSim, PaperLearningRateDestabilisesTheFirstPass) {
  // docs/neuro.md: with the sign of eq 16, eta / T is an integral gain beside the
  // PID; eta = 0.05 at T = 1 ms exceeds the Routh bound of the Table 1 loop (the
  // line's first pass oscillates to ~21 mm), eta = 0.001 stays well inside it.
  auto pid = test::run(test::preset("seed000_table2_line_pid.json"));
  auto paper = test::preset("seed000_table2_line_nn10.json");
  paper.scenario.sim.set("iterations", 1);
  paper.scenario.contourController.values.set("eta", 0.05);
  EXPECT_GT(test::run(paper).metrics.contour.peak, 20 * pid.metrics.contour.peak);
  auto ours = test::preset("seed000_table2_line_nn10.json");
  ours.scenario.sim.set("iterations", 1);
  EXPECT_LT(test::run(ours).metrics.contour.peak, 1.01 * pid.metrics.contour.peak);
}

TEST(NeuroSim, SameSeedSameRunOtherSeedOtherRun) {
  auto a = test::run(test::neuroScenario(test::kCircle10, 250.0 / 3.0, test::neuro(R"("seed": 11)"), 3));
  auto b = test::run(test::neuroScenario(test::kCircle10, 250.0 / 3.0, test::neuro(R"("seed": 11)"), 3));
  auto c = test::run(test::neuroScenario(test::kCircle10, 250.0 / 3.0, test::neuro(R"("seed": 12)"), 3));
  expectSameRun(a, b);
  EXPECT_NE(a.metrics.contour.ise, c.metrics.contour.ise);
}

TEST(NeuroSim, SavedNetContinuesTheRunExactly) {
  // 4 passes, save, then 3 passes from the file == passes 5-7 of a 7-pass run.
  test::TempDir dir("continue");
  const std::string file = dir.file("net.json");
  const std::string params = R"("seed": 3)";
  {
    neuro::WeightsCapture capture;
    test::run(test::neuroScenario(test::kCircle10, 250.0 / 3.0, test::neuro(params), 4));
    ASSERT_TRUE(capture.has());
    EXPECT_EQ(capture.weights().passes, 4);
    neuro::saveWeights(capture.weights(), file);
  }
  auto whole = test::run(test::neuroScenario(test::kCircle10, 250.0 / 3.0, test::neuro(params), 7));
  auto resumed = test::run(test::neuroScenario(test::kCircle10, 250.0 / 3.0,
                                               test::neuro(params + R"(, "weights_file": ")" + file + "\""), 3));
  ASSERT_EQ(resumed.metrics.iterations.size(), 3u);
  for (int p = 0; p < 3; ++p)
    EXPECT_EQ(resumed.metrics.iterations[p].contour.ise, whole.metrics.iterations[4 + p].contour.ise) << p;
  expectSameRun(whole, resumed);
  // Loaded and frozen (eta = 0), the trained net keeps its advantage over the PID loop.
  auto frozen = test::run(test::neuroScenario(test::kCircle10, 250.0 / 3.0,
                                              test::neuro(R"("eta": 0, "weights_file": ")" + file + "\"")));
  auto pid = test::run(test::neuroScenario(test::kCircle10, 250.0 / 3.0, ""));
  EXPECT_LT(frozen.metrics.contour.ise, pid.metrics.contour.ise);
}

TEST(NeuroSim, DivergingLearningStopsWithPassAndTime) {
  auto ls = test::neuroScenario(test::kCircle10, 250.0 / 3.0, test::neuro(R"("eta": 10, "weight_limit": 50)"), 5);
  try {
    test::run(ls);
    FAIL() << "a run with eta = 10 did not stop";
  } catch (const UnstableError& e) {
    EXPECT_TRUE(std::regex_match(std::string(e.what()),
                                 std::regex(R"(unstable: neuro weights exceeded 50 in pass [1-5] at t = [0-9.e-]+ s)")))
        << e.what();
  }
}

TEST(NeuroSim, ThreeAxesGetThreeOutputs) {
  const char* helix = R"({"type": "helix", "center": [0, 0], "radius": 10, "pitch": 4, "turns": 1, "ccw": true})";
  auto pid = test::run(test::neuroScenario(helix, 60, "", 1, test::seed000Axes(true)));
  auto nn = test::run(test::neuroScenario(helix, 60, test::neuro(), 10, test::seed000Axes(true)));
  EXPECT_LT(nn.metrics.contour.ise, pid.metrics.contour.ise);
  // The z axis is driven too: the net's z output changes the z effort by a real amount
  // (0.32 of its RMS here; an ulp passed the old EXPECT_NE) and lowers the z tracking
  // error (to 0.64 of the PID's): asserted at least 0.1 and below 0.8.
  ASSERT_EQ(nn.trace.size(), pid.trace.size());
  double du = 0, u = 0;
  for (std::size_t k = 0; k < nn.trace.size(); ++k) {
    du += (nn.trace.u[2][k] - pid.trace.u[2][k]) * (nn.trace.u[2][k] - pid.trace.u[2][k]);
    u += pid.trace.u[2][k] * pid.trace.u[2][k];
  }
  std::cout << "z: rms(u_nn - u_pid) / rms(u_pid) = " << std::sqrt(du / u) << ", z tracking rms nn / pid = "
            << nn.metrics.tracking[2].rms / pid.metrics.tracking[2].rms << "\n";
  EXPECT_GT(std::sqrt(du / u), 0.1);
  EXPECT_LT(nn.metrics.tracking[2].rms, 0.8 * pid.metrics.tracking[2].rms);
}

TEST(NeuroSim, WithoutContourTermNoEstimatorIsNeeded) {
  // beta = 0: E = E_x + E_y only; the scenario may leave the estimator out.
  auto ls = test::neuroScenario(test::kLine45, 45, R"({"controller": {"type": "neuro", "beta": 0}})", 3);
  auto r = test::run(ls);
  auto pid = test::run(test::neuroScenario(test::kLine45, 45, ""));
  EXPECT_LT(r.metrics.iterations[2].contour.ise, pid.metrics.contour.ise);
  // With beta > 0 the estimator is required.
  try {
    test::neuroScenario(test::kLine45, 45, R"({"controller": {"type": "neuro"}})");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.formatted().find("needs an estimator"), std::string::npos) << e.formatted();
  }
}

TEST(NeuroSim, BadParametersAndFilesAreLocatedErrors) {
  // The error points at the value 0 of "hidden" in the scenario text (which spans
  // several lines: the axes object has line breaks).
  const std::string text = test::neuroScenarioText(test::kLine45, 45, test::neuro(R"("hidden": 0)"));
  const std::size_t at = text.find(R"("hidden": 0)") + std::string(R"("hidden": )").size();
  const std::size_t lineStart = text.rfind('\n', at);
  const long line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  const std::size_t col = at - (lineStart == std::string::npos ? 0 : lineStart + 1) + 1;
  try {
    test::neuroScenario(test::kLine45, 45, test::neuro(R"("hidden": 0)"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: neuro_test.json:" + std::to_string(line) + ":" + std::to_string(col) +
                                 ": contour.controller.hidden = 0 is out of range: needs 1 <= value <= 256");
  }
  EXPECT_THROW(test::neuroScenario(test::kLine45, 45, test::neuro(R"("learning_rate": 0.1)")), InputError);
  EXPECT_THROW(test::neuroScenario(test::kLine45, 45, test::neuro(R"("inputs": "raw")")), InputError);
  auto missing = test::neuroScenario(test::kLine45, 45, test::neuro(R"("weights_file": "/nonexistent/net.json")"));
  try {
    test::run(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: /nonexistent/net.json: cannot open file");
  }
}
