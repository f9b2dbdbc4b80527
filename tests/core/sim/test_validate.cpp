// The one scenario validator (core/sim/validate.h): one test per rule, each checking
// the message and its place (the line and column in the file, or the key path when
// the scenario was built in code).
#include <gtest/gtest.h>

#include <string>

#include "control/axis_controller.h"
#include "control/contour_controller.h"
#include "control/neuro/neuro_entry.h"
#include "estimate/contour_estimator.h"
#include "plant/axis_plant.h"
#include "plant/imperfections.h"
#include "geometry/curves.h"
#include "io/scenario_io.h"
#include "sim/simulation.h"
#include "sim/validate.h"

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

const char* kZAxis = R"(,
    "z": {"plant": {"type": "type1", "time_constant_s": 0.05, "gain_per_s": 10.0}}})";

std::string with(std::string s, const std::string& from, const std::string& to) {
  auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

// "FILE:LINE:COL" of the first character of `needle` in `text`.
std::string placeOf(const std::string& text, const std::string& needle, const std::string& file = "s.json") {
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  int line = 1;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < at; ++i)
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  return file + ":" + std::to_string(line) + ":" + std::to_string(at - lineStart + 1);
}

std::string readError(const std::string& text) {
  try {
    io::readScenarioText(text, "s.json");
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "(no error)";
}

// The good scenario, read, for rules checked on scenarios built in code.
Scenario good() { return io::readScenarioText(kGood, "s.json").scenario; }

std::string codeError(const Scenario& s, const geo::Curve* path = nullptr, bool files = true) {
  ValidateOptions opt;
  opt.path = path;
  opt.files = files;
  try {
    validate(s, opt);
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 0) << "no file: no place";
    return e.formatted();
  }
  return "(no error)";
}

}  // namespace

TEST(Validate, GoodScenarioHasNoIssues) {
  auto ls = io::readScenarioText(kGood, "s.json");
  ValidateOptions opt;
  opt.path = ls.path.get();
  EXPECT_TRUE(scenarioIssues(ls.scenario, opt).empty());
}

TEST(Validate, KeyPathsBecomeJsonPointers) {
  EXPECT_EQ(keyPathToPointer("contour.controller.type"), "/contour/controller/type");
  EXPECT_EQ(keyPathToPointer("compare_estimators[2]"), "/compare_estimators/2");
  EXPECT_EQ(keyPathToPointer("axes.x.plant"), "/axes/x/plant");
  EXPECT_EQ(keyPathToPointer(""), "");
}

TEST(Validate, DocPlacesPointAtTheDeepestKeyTheFileHas) {
  auto doc = JsonDoc::parse(kGood, "s.json");
  DocPlaces places(*doc);
  const std::string text = kGood;
  auto at = [&](const std::string& key) {
    auto loc = places.locate(key);
    EXPECT_TRUE(loc.has_value()) << key;
    return loc ? loc->file + ":" + std::to_string(loc->line) + ":" + std::to_string(loc->col) : std::string();
  };
  EXPECT_EQ(at("feed.rate_mm_s"), placeOf(text, "62"));
  // A key left at its default points at its block.
  EXPECT_EQ(at("feed.profile"), placeOf(text, "{\"rate_mm_s\""));
  // A document without positions has no places: the message names the key.
  auto bare = JsonDoc::fromJson(Json::parse(kGood), "");
  EXPECT_FALSE(DocPlaces(*bare).locate("feed.rate_mm_s").has_value());
}

TEST(Validate, AxesNeedXAndY) {
  Scenario s = good();
  s.axes.pop_back();
  EXPECT_EQ(codeError(s), "error: axes: need x and y (and optionally z)");
}

TEST(Validate, AxesAreXYZInOrder) {
  Scenario s = good();
  s.axes[1].name = "z";
  EXPECT_EQ(codeError(s), "error: axes: axis 2 is 'z': the axes are x, y and optionally z, in that order");
}

TEST(Validate, ValuesOutOfRangeNameTheirKey) {
  Scenario s = good();
  s.axes[0].controller.values.set("kp", -1);
  EXPECT_EQ(codeError(s), "error: axes.x.controller.kp = -1 is out of range: needs 0 <= value <= 10000");
  s = good();
  s.sim.set("sampling_time_s", 0);
  EXPECT_EQ(codeError(s), "error: sampling_time_s = 0 is out of range: needs 0 < value <= 1");
}

TEST(Validate, UnknownParametersAndChoicesAreNamed) {
  Scenario s = good();
  s.feed.set("speed", 3);
  EXPECT_EQ(codeError(s), "error: feed: unknown parameter 'speed'");
  s = good();
  s.feed.setText("profile", "sine");
  EXPECT_EQ(codeError(s), "error: feed.profile = \"sine\" is not one of constant, trapezoid or scurve");
}

TEST(Validate, UnknownModelTypesAreNamed) {
  Scenario s = good();
  s.axes[1].plant.type = "hydraulic";
  EXPECT_EQ(codeError(s),
            "error: axes.y.plant.type: unknown plant type 'hydraulic' (known: type1, mass_friction or second_order)");
  s = good();
  s.estimator = "osculating";
  EXPECT_EQ(codeError(s), "error: contour.estimator: unknown estimator 'osculating' (known: none, tangent, circle, "
                          "velocity, vector_estimate, knot_point or parametric)");
}

TEST(Validate, ContourControllerNeedsAnEstimator) {
  const std::string text = with(kGood, "\"axes\"", R"("contour": {"controller": {"type": "ccc", "gain": 2}},
  "axes")");
  EXPECT_EQ(readError(text), "error: " + placeOf(text, "\"ccc\"") +
                                 ": contour controller 'ccc' needs an estimator: set contour.estimator");
  // In code: the key path instead of the place.
  Scenario s = good();
  s.contourController = ModelConfig{"ccc", {}};
  EXPECT_EQ(codeError(s),
            "error: contour.controller.type: contour controller 'ccc' needs an estimator: set contour.estimator");
  // The neuro controller without a contour term needs none.
  s.contourController = ModelConfig{"neuro", {}};
  s.contourController.values.set("beta", 0);
  EXPECT_EQ(codeError(s), "(no error)");
}

TEST(Validate, ComparedEstimatorsAreKnownAndListedOnce) {
  std::string text = with(kGood, "\"axes\"", R"("compare_estimators": ["tangent", "osculating"],
  "axes")");
  EXPECT_EQ(readError(text), "error: " + placeOf(text, "\"osculating\"") +
                                 ": unknown estimator 'osculating' (known: tangent, circle, velocity, "
                                 "vector_estimate, knot_point or parametric)");
  text = with(kGood, "\"axes\"", R"("compare_estimators": ["tangent", "circle", "tangent"],
  "axes")");
  const std::size_t second = text.find("\"tangent\"", text.find("\"circle\""));
  EXPECT_EQ(readError(text), "error: " + placeOf(text.substr(0, second) + "@", "@") +
                                 ": estimator 'tangent' is listed twice");
}

TEST(Validate, ThreeDPathNeedsAZAxis) {
  const std::string text = with(kGood, "\"to\": [10, 10]", "\"to\": [10, 10, 5]");
  EXPECT_EQ(readError(text), "error: " + placeOf(text, "{\"type\": \"line\"") +
                                 ": the path is 3-D (z varies) but axes has no 'z' entry");
  // The same rule in code, with the caller's wording for the axes.
  class Machine final : public ScenarioPlaces {
   public:
    std::string missingZ() const override { return "the machine has no Z axis"; }
  };
  auto line3 = geo::makeLine(geo::Vec3(0, 0, 0), geo::Vec3(10, 10, 5));
  ValidateOptions opt;
  opt.path = line3.get();
  try {
    validate(good(), opt, Machine{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: path: the path is 3-D (z varies) but the machine has no Z axis");
  }
}

TEST(Validate, TwoDOnlyEstimatorsRefuseThreeDPaths) {
  std::string text = with(kGood, "\"to\": [10, 10]", "\"to\": [10, 10, 5]");
  text = with(text, "\"kd\": 0.1}}}", std::string("\"kd\": 0.1}}") + kZAxis);
  text = with(text, "\"axes\"", R"("contour": {"estimator": "circle", "controller": {"type": "ccc"}},
  "axes")");
  EXPECT_EQ(readError(text), "error: " + placeOf(text, "\"circle\"") +
                                 ": estimator 'circle' is 2-D only and the path is 3-D (use tangent, "
                                 "vector_estimate, knot_point or parametric)");
  // A 3-D model is fine; a 2-D compared model is refused at its list entry.
  text = with(text, "\"circle\"", "\"tangent\"");
  EXPECT_EQ(readError(text), "(no error)");
  text = with(text, "\"axes\"", R"("compare_estimators": ["parametric", "velocity"],
  "axes")");
  EXPECT_EQ(readError(text), "error: " + placeOf(text, "\"velocity\"") +
                                 ": estimator 'velocity' is 2-D only and the path is 3-D (use tangent, "
                                 "vector_estimate, knot_point or parametric)");
}

TEST(Validate, FilesTheParametersNameMustExist) {
  Scenario s = good();
  s.baseDir = "/nonexistent/contourlab";
  s.estimator = "tangent";
  s.contourController = ModelConfig{"neuro", defaultValues(neuroDesc())};
  s.contourController.values.setText("weights_file", "net.json");
  EXPECT_EQ(codeError(s), "error: contour.controller.weights_file: file 'net.json' not found (looked for "
                          "/nonexistent/contourlab/net.json)");
  // The scenario reader leaves the check to the run (files = false).
  EXPECT_EQ(codeError(s, nullptr, false), "(no error)");
  s.contourController.values.setText("weights_file", "");
  EXPECT_EQ(codeError(s), "(no error)");
}

TEST(Validate, FeedMustNotCrossThePathInOneSample) {
  const std::string text = with(kGood, "\"rate_mm_s\": 62", "\"rate_mm_s\": 20000");
  EXPECT_EQ(readError(text), "error: " + placeOf(text, "20000") +
                                 ": feed.rate_mm_s = 20000 covers the path (14.1421 mm) in less than one "
                                 "sampling period (0.001 s)");
}

TEST(Validate, AllIssuesAreListedInOrder) {
  Scenario s = good();
  s.axes[0].controller.values.set("kp", -1);
  s.contourController = ModelConfig{"ccc", {}};
  s.compareEstimators = {"tangent", "tangent"};
  const auto issues = scenarioIssues(s);
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_EQ(issues[0].key, "axes.x.controller.kp");
  EXPECT_EQ(issues[1].key, "contour.controller.type");
  EXPECT_EQ(issues[2].key, "compare_estimators[1]");
  EXPECT_EQ(issues[2].message, "estimator 'tangent' is listed twice");
}

TEST(Validate, EveryModelParameterIsBoundToItsParamsStruct) {
  // One declaration per parameter: each description of every registry row points
  // at the member it fills, so no model reads its values by key again.
  std::vector<const ModelDesc*> all = {&simulationDesc(), &feedDesc(), &disturbanceDesc(), &imperfectionsDesc()};
  for (const auto& t : {plantDescs(), axisControllerDescs(), estimatorDescs(), contourControllerDescs()})
    all.insert(all.end(), t.begin(), t.end());
  for (const ModelDesc* d : all)
    for (const ParamDesc& p : d->params) EXPECT_TRUE(p.field != nullptr) << d->family << " " << d->type << "." << p.key;
}
