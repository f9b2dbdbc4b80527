// TUNE.json: every bad input is a located InputError found before anything runs.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <filesystem>

#include "tune/tune.h"
#include "tune_test_util.h"

namespace cl::tune {
namespace {

using ::testing::HasSubstr;
using testing::circleTune;
using testing::writeTune;

const char* kKp = R"([{"key": "axes.x.controller.kp", "min": 1, "max": 50, "log": true}])";

// Reads `text` and returns the error (fails the test when there is none).
InputError readError(const std::string& name, const std::string& text) {
  const std::string file = writeTune(name, text);
  try {
    readTuneFile(file);
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, file) << e.formatted();
    return e;
  }
  ADD_FAILURE() << "no error for " << name;
  return InputError({}, "");
}

TEST(TuneRead, AGoodFileResolvesEveryVariableInEveryScenario) {
  const std::string set = "\"" + testing::paperScenario("seed001_table5_circle_ccc.json") + "\", \"" +
                          testing::paperScenario("seed001_fig11_line_ccc.json") + "\"";
  const TuneSpec spec = readTuneFile(writeTune(
      "good", "{\"scenarios\": [" + set + R"(],
      "variables": [{"key": "axes.y.controller.kd", "min": 0.01, "max": 1, "log": true},
                    {"key": "contour.controller.gain", "min": 1, "max": 100}],
      "objective": "ise", "algorithm": "neldermead", "max_evaluations": 7, "seed": 42, "starts": 3})"));
  ASSERT_EQ(spec.scenarios.size(), 2u);
  ASSERT_EQ(spec.variables.size(), 2u);
  EXPECT_EQ(spec.objective, Objective::Ise);
  EXPECT_EQ(spec.algorithm, Algorithm::NelderMead);
  EXPECT_EQ(spec.maxEvaluations, 7);
  EXPECT_EQ(spec.seed, 42u);
  EXPECT_EQ(spec.starts, 3);
  const TuneVariable& kd = spec.variables[0];
  EXPECT_TRUE(kd.log);
  ASSERT_EQ(kd.targets.size(), 2u);
  EXPECT_EQ(kd.targets[0].block, ParamTarget::Block::AxisController);
  EXPECT_EQ(kd.targets[0].axis, 1);
  EXPECT_EQ(kd.targets[0].param, "kd");
  EXPECT_EQ(spec.variables[1].targets[1].block, ParamTarget::Block::ContourController);
  // The value each scenario runs with, read through the description.
  EXPECT_DOUBLE_EQ(currentValue(spec.scenarios[0].loaded.scenario, kd.targets[0]), 0.1);
  EXPECT_DOUBLE_EQ(currentValue(spec.scenarios[0].loaded.scenario, spec.variables[1].targets[0]), 20.0);
}

TEST(TuneRead, SettingAValueGoesThroughTheTarget) {
  TuneSpec spec = readTuneFile(writeTune("set", circleTune(kKp)));
  Scenario s = spec.scenarios[0].loaded.scenario;
  setValue(s, spec.variables[0].targets[0], 12.5);
  EXPECT_DOUBLE_EQ(s.axes[0].controller.values.get("kp"), 12.5);
  EXPECT_DOUBLE_EQ(s.axes[1].controller.values.get("kp"), 5.0);  // the other axis untouched
}

TEST(TuneRead, AnUnknownKeyNamesTheModelAndItsNumericKeys) {
  const InputError e = readError("unknown_key", circleTune(R"([{"key": "axes.x.controller.kq", "min": 1, "max": 5}])"));
  EXPECT_THAT(e.message(), HasSubstr("axes.x.controller.kq: the 'pid' controller of axes.x has no parameter 'kq'"));
  EXPECT_THAT(e.message(), HasSubstr("kp, ki, kd"));
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().col, 24);  // the key's value
}

TEST(TuneRead, ANonNumericKeyIsRefused) {
  const InputError e = readError("choice_key", circleTune(R"([{"key": "feed.profile", "min": 0, "max": 1}])"));
  EXPECT_THAT(e.message(), HasSubstr("'profile' of the feed block is not a number"));
}

TEST(TuneRead, AKeyOfABlockTheScenarioDoesNotHaveIsRefused) {
  EXPECT_THAT(readError("no_axis", circleTune(R"([{"key": "axes.z.controller.kp", "min": 1, "max": 5}])")).message(),
              HasSubstr("the scenario has no axis 'z'"));
  EXPECT_THAT(readError("path_key", circleTune(R"([{"key": "path.radius", "min": 1, "max": 5}])")).message(),
              HasSubstr("path keys cannot be tuned"));
  EXPECT_THAT(readError("bad_block", circleTune(R"([{"key": "contour.gain", "min": 1, "max": 5}])")).message(),
              HasSubstr("contour.controller.<key>"));
}

TEST(TuneRead, BoundsAreChecked) {
  const InputError e = readError("min_max", circleTune(R"([{"key": "axes.x.controller.kp", "min": 5, "max": 5}])"));
  EXPECT_THAT(e.message(), HasSubstr("max (5) must be greater than min (5)"));
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().col, 65);  // at max
  EXPECT_THAT(readError("log_min", circleTune(R"([{"key": "axes.x.controller.kd", "min": 0, "max": 1, "log": true}])"))
                  .message(),
              HasSubstr("a log-scale variable needs min > 0, not 0"));
  // Beyond the parameter's own range (pid kd: 0 <= kd <= 1000).
  EXPECT_THAT(readError("range", circleTune(R"([{"key": "axes.x.controller.kd", "min": 0, "max": 5000}])")).message(),
              HasSubstr("max 5000 of axes.x.controller.kd is outside the parameter's range"));
}

TEST(TuneRead, UnknownObjectiveAndAlgorithmListTheKnownOnes) {
  const std::string vars = R"([{"key": "axes.x.controller.kp", "min": 1, "max": 50},
                               {"key": "axes.y.controller.kp", "min": 1, "max": 50}])";
  std::string text = circleTune(vars);
  text.replace(text.find("\"peak\""), 6, "\"worst\"");
  EXPECT_THAT(readError("objective", text).message(),
              HasSubstr("unknown objective 'worst' (known: peak, ise, rms, mean)"));
  EXPECT_THAT(readError("algorithm", circleTune(vars, ", \"algorithm\": \"simplex\"")).message(),
              HasSubstr("unknown algorithm 'simplex' (known: bobyqa, neldermead, crs2, isres, cobyla)"));
}

TEST(TuneRead, AMissingScenarioFileIsLocatedAtItsName) {
  const InputError e = readError("missing", std::string("{\"scenarios\": [\"no_such.json\"], \"variables\": ") + kKp +
                                                ", \"objective\": \"peak\"}");
  EXPECT_THAT(e.message(), HasSubstr("scenario file 'no_such.json' not found"));
  EXPECT_EQ(e.loc().line, 1);
  EXPECT_EQ(e.loc().col, 16);
}

TEST(TuneRead, ConstraintsAreChecked) {
  EXPECT_THAT(readError("c_key", circleTune(kKp, R"(, "constraints": {"overshoot": 1})")).message(),
              HasSubstr("overshoot"));
  EXPECT_THAT(readError("c_pm", circleTune(kKp, R"(, "constraints": {"phase_margin_deg": 200})")).message(),
              HasSubstr("phase_margin_deg must be between 0 and 180"));
  // The preset's plants have no saturation to stay below.
  EXPECT_THAT(readError("c_sat", circleTune(kKp, R"(, "constraints": {"effort_peak": "saturation"})")).message(),
              HasSubstr("axes.x.plant has no saturation"));
  EXPECT_THAT(readError("c_match", circleTune(kKp, R"(, "constraints": {"match_axes": 2})")).message(),
              HasSubstr("match_axes is true"));
  const TuneSpec spec = readTuneFile(
      writeTune("c_ok", circleTune(kKp, R"(, "constraints": {"phase_margin_deg": 45, "match_axes": true, "effort_peak": 8})")));
  EXPECT_EQ(spec.algorithm, Algorithm::Cobyla);  // the default with constraints
  EXPECT_EQ(spec.constraints.names(), (std::vector<std::string>{"phase_margin_deg", "effort_peak", "match_axes"}));
  EXPECT_DOUBLE_EQ(*spec.constraints.matchAxes, 0.01);
}

TEST(TuneRead, TheShippedExamplesRead) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(CONTOURLAB_SOURCE_DIR) + "/resources/tuning")) {
    if (!e.path().string().ends_with(".tune.json")) continue;
    EXPECT_NO_THROW(readTuneFile(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 4);
}

}  // namespace
}  // namespace cl::tune
