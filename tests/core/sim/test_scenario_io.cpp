// Scenario files: located errors for every kind of bad input, and round trips.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/scenario_io.h"
#include "sim_fixtures.h"

using namespace cl;

namespace {

const char* kGood = R"({
  "name": "good",
  "sampling_time_s": 0.001,
  "path": {"type": "line", "from": [0, 0], "to": [10, 10]},
  "feed": {"rate_mm_s": 62},
  "axes": {
    "x": {"plant": {"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10.0},
          "controller": {"type": "pid", "kp": 5, "ki": 0, "kd": 0.1}},
    "y": {"plant": {"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5},
          "controller": {"type": "pid", "kp": 5, "ki": 0, "kd": 0.1}}}
})";

// Replaces the first occurrence of `from` in the good scenario.
std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

std::string errorOf(const std::string& text) {
  try {
    io::readScenarioText(text, "s.json");
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "(no error)";
}

}  // namespace

TEST(ScenarioIO, GoodScenarioReads) {
  auto ls = io::readScenarioText(kGood, "s.json");
  EXPECT_EQ(ls.scenario.name, "good");
  EXPECT_EQ(ls.scenario.naxes(), 2);
  EXPECT_DOUBLE_EQ(ls.scenario.axes[1].plant.values.get("gain_per_s"), 11.5);
  EXPECT_EQ(ls.path->dim(), 2);
}

TEST(ScenarioIO, MalformedJson) {
  EXPECT_EQ(errorOf("{\n  \"name\": \"x\",\n  \"feed\": {\"rate_mm_s\": 6 2}\n}").substr(0, 19), "error: s.json:3:27:");
}

TEST(ScenarioIO, UnknownKeysAreNamedWithTheirPlace) {
  EXPECT_EQ(errorOf(with("\"name\": \"good\"", "\"nme\": \"good\"")),
            "error: s.json:2:3: unknown key 'nme' at the top level (allowed: name description path feed axes "
            "contour compare_estimators disturbance paper machine sampling_time_s iterations settle_time_s "
            "divergence_limit_mm)");
  std::string e = errorOf(with("\"gain_per_s\": 10.0", "\"gain_per_s\": 10.0, \"gian\": 1"));
  EXPECT_NE(e.find("error: s.json:7:84:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'gian' in axes.x.plant"), std::string::npos) << e;
}

TEST(ScenarioIO, WrongTypesAndRanges) {
  EXPECT_EQ(errorOf(with("\"rate_mm_s\": 62", "\"rate_mm_s\": \"62\"")),
            "error: s.json:5:25: feed.rate_mm_s must be a number, not a string");
  std::string e = errorOf(with("\"rate_mm_s\": 62", "\"rate_mm_s\": 0"));
  EXPECT_NE(e.find("error: s.json:5:25: feed.rate_mm_s = 0 is out of range: needs 0 < value"), std::string::npos) << e;
  e = errorOf(with("\"sampling_time_s\": 0.001", "\"sampling_time_s\": -0.001"));
  EXPECT_NE(e.find("error: s.json:3:22: sampling_time_s = -0.001 is out of range"), std::string::npos) << e;
  e = errorOf(with("\"time_constant_s\": 0.045", "\"time_constant_s\": -1"));
  EXPECT_NE(e.find("axes.x.plant.time_constant_s = -1 is out of range"), std::string::npos) << e;
  // JSON has no NaN or infinity; a number too large for a double is the way to write one.
  e = errorOf(with("\"time_constant_s\": 0.045", "\"time_constant_s\": 1e999"));
  EXPECT_NE(e.find("error: s.json:7:57: malformed JSON: number 1e999 is out of range"), std::string::npos) << e;
  e = errorOf(with("\"type\": \"type1\"", "\"type\": \"type9\""));
  EXPECT_NE(e.find("error: s.json:7:29: unknown plant type 'type9' (known: "), std::string::npos) << e;
}

TEST(ScenarioIO, MissingPiecesAreNamed) {
  std::string e = errorOf(with("\"feed\": {\"rate_mm_s\": 62},", ""));
  EXPECT_NE(e.find("missing key 'feed'"), std::string::npos) << e;
  e = errorOf(with("\"rate_mm_s\": 62", "\"profile\": \"trapezoid\""));
  EXPECT_NE(e.find("missing key 'rate_mm_s' in feed"), std::string::npos) << e;
}

TEST(ScenarioIO, DegenerateCurveIsLocated) {
  std::string e = errorOf(with("\"to\": [10, 10]", "\"to\": [0, 0]"));
  EXPECT_NE(e.find("error: s.json:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("path.to equals from: a line needs two different points"), std::string::npos) << e;
}

TEST(ScenarioIO, ThreeDPathNeedsAZAxis) {
  std::string e = errorOf(with("\"to\": [10, 10]", "\"to\": [10, 10, 5]"));
  EXPECT_NE(e.find("the path is 3-D (z varies) but axes has no 'z' entry"), std::string::npos) << e;
}

TEST(ScenarioIO, WriteReadRoundTrip) {
  auto ls = io::readScenarioText(kGood, "s.json");
  std::string text = io::writeScenario(ls.scenario);
  auto again = io::readScenarioText(text, "again.json");
  EXPECT_EQ(io::writeScenario(again.scenario), text);
  EXPECT_EQ(again.scenario.axes[0].controller, ls.scenario.axes[0].controller);
  EXPECT_EQ(again.scenario.feed, ls.scenario.feed);
}

TEST(ScenarioIO, DocsAreUpToDate) {
  std::ifstream in(std::string(CONTOURLAB_SOURCE_DIR) + "/docs/scenario.md");
  ASSERT_TRUE(in) << "docs/scenario.md is missing: run contourlab-cli docs scenario > docs/scenario.md";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), io::scenarioReferenceMarkdown())
      << "docs/scenario.md is stale: run contourlab-cli docs scenario > docs/scenario.md";
}

TEST(ScenarioIO, EveryPresetReads) {
  // Every scenario shipped under resources/scenarios. Studies (*.study.json) and saved
  // neural-net weights (folders *_weights) are other formats with their own tests.
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios")) {
    const std::string f = e.path().string();
    if (e.path().extension() != ".json" || f.ends_with(".study.json")) continue;
    if (e.path().parent_path().filename().string().ends_with("_weights")) continue;
    EXPECT_NO_THROW(io::readScenarioFile(f)) << f;
    ++n;
  }
  EXPECT_GE(n, 10);
}

// The example paths run end to end; the NURBS circle is the default scenario's circle
// drawn as a rational quadratic, so the whole run must agree with it (exact conic).
TEST(ScenarioIO, ExamplesRunAndTheNurbsCircleEqualsTheAnalyticOne) {
  const std::string dir = std::string(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios/";
  for (const char* f : {"gcode_pocket.json", "dxf_slot.json", "csv_wave.json", "bezier_loop.json"}) {
    auto ls = io::readScenarioFile(dir + "examples/" + f);
    SimResult r = simulate(ls.scenario, *ls.path);
    EXPECT_GT(r.metrics.samples, 1000u) << f;
    EXPECT_GT(r.metrics.contour.peak, 0.0) << f;
    EXPECT_LT(r.metrics.contour.peak, 0.5) << f;
  }
  auto a = io::readScenarioFile(dir + "default.json");
  auto b = io::readScenarioFile(dir + "examples/nurbs_circle.json");
  SimResult ra = simulate(a.scenario, *a.path);
  SimResult rb = simulate(b.scenario, *b.path);
  ASSERT_EQ(ra.metrics.samples, rb.metrics.samples);
  double worst = 0;
  for (std::size_t i = 0; i < ra.trace.epsReal.size(); ++i)
    worst = std::max(worst, std::abs(ra.trace.epsReal[i] - rb.trace.epsReal[i]));
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(ra.metrics.contour.ise, rb.metrics.contour.ise, 1e-9 * ra.metrics.contour.ise);
}
