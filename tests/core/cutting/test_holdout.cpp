// Force errors and the hold-out study (seed 003 Tables 8-10).
#include <gtest/gtest.h>

#include <iostream>
#include <set>

#include "cutting/holdout.h"
#include "cutting/lee1998.h"
#include "helpers.h"
#include "paper_tables.h"

using namespace cl;
using namespace cl::cutting;
using namespace cl::cutting::testing;

namespace {
HoldoutOptions quick(int omit, int repeats) {
  HoldoutOptions o;
  o.omit = omit;
  o.repeats = repeats;
  o.seed = 7;
  o.mlp.hidden = 10;
  o.mlp.maxEpochs = 3000;
  return o;
}
}  // namespace

TEST(Errors, Table6GivesTheLmsAErrorsOfItsFourteenTests) {
  // Our error measure on the paper's own Table 6 (forces from Table 5's calculated
  // coefficients): mean |Fcalc - Fexp| / |Fexp| over its 14 tests.
  double ex = 0, ey = 0;
  for (const auto& r : kTable6) {
    ex += std::fabs(r.fxCalc - r.fxExp) / std::fabs(r.fxExp) * 100 / kTable6.size();
    ey += std::fabs(r.fyCalc - r.fyExp) / std::fabs(r.fyExp) * 100 / kTable6.size();
  }
  // The same through our code: the 14 tests with Table 5's calculated coefficients.
  PreparedTests data;
  for (const auto& r : kTable5) {
    data.tests.push_back(lee1998Test(r.test));
    data.samples.push_back({inputsOf(lee1998Test(r.test).cond), {r.ktCalc * kTableKtUnit, r.krCalc}});
  }
  // A "model" that returns Table 5's calculated coefficients for its tests.
  struct Lookup : CoefficientModel {
    std::vector<FitSample> table;
    std::string_view method() const override { return "table5"; }
    Coefficients predict(const ModelInputs& in) const override {
      for (const auto& s : table)
        if (s.in.d == in.d && s.in.rd == in.rd && s.in.ad == in.ad && s.in.f == in.f && s.in.v == in.v) return s.k;
      return {};
    }
    Json toJson() const override { return {}; }
  } model;
  model.table = data.samples;
  ErrorSummary s = summarize(predictTests(model, data));
  EXPECT_EQ(s.tests, 14);
  EXPECT_NEAR(s.fxPct, ex, 0.05);
  EXPECT_NEAR(s.fyPct, ey, 0.05);
  // 23.4 % and 24.0 % over these 14 (Table 8 gives 31.3 % and 33.1 % over all 74).
  EXPECT_NEAR(s.fxPct, 23.4, 0.05);
  EXPECT_NEAR(s.fyPct, 24.0, 0.05);
}

TEST(Errors, SummaryLeavesOutZeroMeasuredComponents) {
  std::vector<TestPrediction> p(3);
  p[0].fxErrPct = 10, p[0].fyErrPct = 2;
  p[1].fxErrPct = NAN, p[1].fyErrPct = 4;
  p[2].fxErrPct = 20, p[2].fyErrPct = 6;
  ErrorSummary s = summarize(p);
  EXPECT_EQ(s.tests, 3);
  EXPECT_DOUBLE_EQ(s.fxPct, 15);
  EXPECT_DOUBLE_EQ(s.fyPct, 4);
  s = summarize(p, {true, false, false});
  EXPECT_DOUBLE_EQ(s.fxPct, 10);
}

TEST(Holdout, OmitsTheRequestedNumberOfDistinctTestsDeterministically) {
  PreparedTests data = prepareTests(lee1998Tests().tests);
  HoldoutResult a = runHoldout(data, quick(6, 2)), b = runHoldout(data, quick(6, 2));
  ASSERT_EQ(a.omitted.size(), 6u);
  EXPECT_EQ(std::set<std::string>(a.omitted.begin(), a.omitted.end()).size(), 6u);
  EXPECT_EQ(a.trainedOn, 12);
  EXPECT_EQ(a.omitted, b.omitted);
  ASSERT_EQ(a.nets.size(), 2u);
  EXPECT_EQ(a.nets[0].all.fxPct, b.nets[0].all.fxPct);
  EXPECT_NE(a.nets[0].seed, a.nets[1].seed);
  EXPECT_NE(a.nets[0].all.fxPct, a.nets[1].all.fxPct);
  EXPECT_DOUBLE_EQ(a.netAverage.fxPct, 0.5 * (a.nets[0].all.fxPct + a.nets[1].all.fxPct));
  EXPECT_EQ(a.lmsA.tests, 18);
  EXPECT_EQ(a.lmsAOmitted.tests, 6);
  HoldoutOptions other = quick(6, 0);
  other.seed = 8;
  EXPECT_NE(runHoldout(data, other).omitted, a.omitted);
}

TEST(Holdout, WithoutOmissionTheNetsFitBetterThanLeastSquares) {
  // Table 8: trained on all tests, the nets' errors are far below LMS A and B.
  PreparedTests data = prepareTests(lee1998Tests().tests);
  HoldoutOptions o = quick(0, 2);
  o.mlp.hidden = 30;
  o.mlp.maxEpochs = 50000;
  HoldoutResult r = runHoldout(data, o);
  EXPECT_TRUE(r.omitted.empty());
  EXPECT_EQ(r.trainedOn, 18);
  EXPECT_LT(r.netAverage.fxPct, 0.2 * r.lmsB.fxPct);
  EXPECT_LT(r.netAverage.fyPct, 0.2 * r.lmsB.fyPct);
  EXPECT_LT(r.lmsB.fyPct, r.lmsA.fyPct);  // Table 8: LMS B 15.6 % < LMS A 33.1 % in Fy
  ASSERT_TRUE(r.bestNet);
}

TEST(Holdout, OmittedTestsAreWorseThanTrainedOnes) {
  // Tables 9-10: errors grow with the number of omitted tests; on the omitted
  // tests themselves they are much larger than on the trained ones.
  PreparedTests data = prepareTests(lee1998Tests().tests);
  HoldoutResult r = runHoldout(data, quick(4, 2));
  EXPECT_GT(r.netAverageOmitted.fyPct, r.netAverage.fyPct);
  // By a factor: the paper's nets go from 0.19 % (Fy, nothing omitted, Table 8) to
  // 15.5 % with 6 omitted (Table 9); ours predict the omitted tests 3-6 x worse than the
  // average over all (docs/cutting.md). Asserted: at least 2 x, in Fx and Fy.
  std::cout << "omitted / all: fx " << r.netAverageOmitted.fxPct / r.netAverage.fxPct << ", fy "
            << r.netAverageOmitted.fyPct / r.netAverage.fyPct << "\n";
  EXPECT_GT(r.netAverageOmitted.fyPct, 2.0 * r.netAverage.fyPct);
  EXPECT_GT(r.netAverageOmitted.fxPct, 2.0 * r.netAverage.fxPct);
}

TEST(Holdout, TooManyOmittedAndCancel) {
  PreparedTests data = prepareTests(lee1998Tests().tests);
  EXPECT_EQ(errorOf([&] { runHoldout(data, quick(17, 1)); }),
            "error: cannot omit 17 of 18 usable tests: at least 2 must remain for training");
  HoldoutOptions o = quick(2, 5);
  int calls = 0;
  o.progress = [&](int done, int total) {
    EXPECT_EQ(total, 5);
    EXPECT_EQ(done, ++calls);
    return done < 2;
  };
  EXPECT_THROW(runHoldout(data, o), Cancelled);
  EXPECT_EQ(calls, 2);
}

TEST(Holdout, NonPhysicalTestsAreExcluded) {
  std::vector<CuttingTest> tests = lee1998Tests().tests;
  tests[3].fxN = -500;
  tests[3].fyN = -900;
  PreparedTests data = prepareTests(tests);
  EXPECT_EQ(data.tests.size(), 17u);
  ASSERT_EQ(data.excluded.size(), 1u);
  EXPECT_EQ(data.excluded[0], tests[3].id);
  EXPECT_EQ(data.reasons[0], "the forces need K_T <= 0 (no positive specific cutting force explains them)");
}

TEST(Synthetic, TestsOnTable1ConditionsFromTheModel) {
  LmsModel truth = lee1998::table4Model();
  auto syn = lee1998::syntheticTests(truth, lee1998Tests().tests, 56, 3);
  ASSERT_EQ(syn.size(), 56u);
  std::set<std::string> ids;
  for (const auto& t : syn) {
    ids.insert(t.id);
    for (const auto& p : lee1998Tests().tests)
      EXPECT_FALSE(p.cond.diameterMm == t.cond.diameterMm && p.cond.radialDepthMm == t.cond.radialDepthMm &&
                   p.cond.axialDepthMm == t.cond.axialDepthMm && p.cond.feedMmMin == t.cond.feedMmMin &&
                   p.cond.spindleRpm == t.cond.spindleRpm);
    Identification id = identify(t.cond, t.fxN, t.fyN);
    Coefficients k = truth.predict(inputsOf(t.cond));
    EXPECT_NEAR(id.k.ktNmm2, k.ktNmm2, 1e-9 * k.ktNmm2);
  }
  EXPECT_EQ(ids.size(), 56u);
  EXPECT_EQ(lee1998::table1Conditions().size(), 180u);
}
