// The run budget (issue 15 item 4): absurd runs are refused before anything per
// sample is allocated, naming the key and the estimate.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/reference_stage.h"
#include "sim/run_budget.h"
#include "sim_fixtures.h"

using namespace cl;

namespace {

std::string refusal(const std::string& path, double feed, const std::string& extra, std::string* key = nullptr) {
  auto ls = test::scenario(path, feed, test::type1Axes(0.045, 10, 0.065, 11.5, 5), extra);
  try {
    SimOptions opt;
    opt.recordTrace = false;
    simulate(ls.scenario, *ls.path, opt);
  } catch (const sim::RunBudgetError& e) {
    if (key) *key = e.key();
    return e.message();
  }
  return "(ran)";
}

const char* kCircle = R"({"type": "circle", "center": [0, 0], "radius": 10})";

}  // namespace

TEST(RunBudget, TheEstimateIsPathLengthOverFeedOverT) {
  auto ls = test::scenario(R"({"type": "circle", "center": [0, 0], "radius": 10, "turns": 100})", 62,
                           test::type1Axes(0.045, 10, 0.065, 11.5, 5), R"(, "settle_time_s": 0.5, "iterations": 2)");
  sim::ReferenceStage ref;
  ref.plan(ls.scenario, *ls.path);
  const sim::RunEstimate e = sim::estimateRun(ls.scenario, ref, 100.0);
  const double knots = 2 * std::numbers::pi * 10 * 100 / 62 / 1e-3;  // 101,342 and the end point
  EXPECT_NEAR(e.knotSamples, knots, 3.0);
  EXPECT_EQ(e.settleSamples, 500.0);
  EXPECT_EQ(e.passes, 2.0);
  EXPECT_NEAR(e.samples, 2 * (knots + 500), 6.0);
  EXPECT_NEAR(e.bytes, 100.0 * (knots + 500), 300.0);
}

TEST(RunBudget, ATinyFeedIsRefusedNamingTheFeed) {
  std::string key;
  EXPECT_EQ(refusal(R"({"type": "circle", "center": [0, 0], "radius": 10, "turns": 100})", 1e-3, "", &key),
            "feed.rate_mm_s: the run would need 6.3e9 samples (limit 1e8, raise with --max-samples)");
  EXPECT_EQ(key, "feed.rate_mm_s");
}

TEST(RunBudget, AHugeRadiusIsRefusedNamingTheRadius) {
  std::string key;
  const std::string m = refusal(R"({"type": "circle", "center": [0, 0], "radius": 1e300})", 62, "", &key);
  EXPECT_EQ(key, "path.radius");
  EXPECT_EQ(m, "path.radius: the run would need 1e302 samples (limit 1e8, raise with --max-samples)");
}

TEST(RunBudget, ATinySamplingTimeIsRefusedNamingIt) {
  std::string key;
  const std::string m = refusal(kCircle, 62, R"(, "sampling_time_s": 1e-308)", &key);
  EXPECT_EQ(key, "sampling_time_s");
  EXPECT_EQ(m, "sampling_time_s: the run would need 1e308 samples (limit 1e8, raise with --max-samples)");
}

TEST(RunBudget, PassesAndSettleTimeAreBlamedWhenTheyMakeTheRunLong) {
  std::string key;
  const std::string m = refusal(kCircle, 62, R"(, "iterations": 100000)", &key);
  EXPECT_EQ(key, "iterations");
  // 1,016 samples per pass (an upper bound) times 10^5: just over the limit.
  EXPECT_EQ(m, "iterations: the run would need 1.016e8 samples, 1016 per pass times 1e5 passes (limit 1e8, raise "
               "with --max-samples)");
  refusal(R"({"type": "line", "from": [0, 0], "to": [1, 0]})", 62, R"(, "settle_time_s": 100, "sampling_time_s": 1e-6)",
          &key);
  EXPECT_EQ(key, "settle_time_s");
}

TEST(RunBudget, TheLimitCanBeRaisedAndMemoryIsCheckedToo) {
  auto ls = test::scenario(R"({"type": "circle", "center": [0, 0], "radius": 10, "turns": 100})", 1e-3,
                           test::type1Axes(0.045, 10, 0.065, 11.5, 5));
  SimOptions opt;
  opt.budget.maxSamples = 1e20;
  opt.budget.maxBytes = 1e9;
  try {
    simulate(ls.scenario, *ls.path, opt);  // with a trace: 6.3e9 rows of 161 bytes
    FAIL() << "ran";
  } catch (const sim::RunBudgetError& e) {
    EXPECT_EQ(e.key(), "feed.rate_mm_s");
    EXPECT_NE(e.message().find("would need 1e3 GB of memory"), std::string::npos) << e.message();
  }
  // Within the limits the run goes ahead.
  auto ok = test::scenario(kCircle, 62, test::type1Axes(0.045, 10, 0.065, 11.5, 5));
  opt.budget.maxSamples = 1100;
  EXPECT_EQ(simulate(ok.scenario, *ok.path, opt).metrics.samples, 1015u);
}

TEST(RunBudget, NumbersAndLimitsAsTheyAreWritten) {
  EXPECT_EQ(sim::roughNumber(6.28e10), "6.3e10");
  EXPECT_EQ(sim::roughNumber(1e8), "1e8");
  EXPECT_EQ(sim::roughNumber(2.5e-3), "0.0025");
  EXPECT_EQ(sim::roughNumber(HUGE_VAL), "more than 1e308");
  EXPECT_EQ(sim::parseSampleLimit("1e9"), 1e9);
  EXPECT_EQ(sim::parseSampleLimit("250000000"), 2.5e8);
  EXPECT_FALSE(sim::parseSampleLimit("0.5"));
  EXPECT_FALSE(sim::parseSampleLimit("1e9x"));
  EXPECT_FALSE(sim::parseSampleLimit("inf"));
  EXPECT_FALSE(sim::parseSampleLimit(""));
}

TEST(RunBudget, TheBlamedKeyIsLocatedInTheFile) {
  auto doc = JsonDoc::parse("{\n  \"feed\": {\"rate_mm_s\": 1e-3},\n  \"path\": {\"type\": \"circle\"}\n}", "s.json");
  const SourceLoc f = sim::locateScenarioKey(*doc, "feed.rate_mm_s");
  EXPECT_EQ(f.file, "s.json");
  EXPECT_EQ(f.line, 2);
  EXPECT_EQ(f.col, 25);
  const SourceLoc r = sim::locateScenarioKey(*doc, "path.radius");  // not written: its block
  EXPECT_EQ(r.line, 3);
  EXPECT_EQ(r.col, 11);
  const SourceLoc t = sim::locateScenarioKey(*doc, "sampling_time_s");  // not written at all
  EXPECT_EQ(t.line, 1);
  EXPECT_EQ(t.col, 1);
}
