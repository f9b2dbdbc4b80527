// Least-squares models A and B: the paper's Table 4 against Table 5, exact
// recovery of known polynomials, rank deficiency, model files.
#include <gtest/gtest.h>

#include <cmath>

#include "cutting/holdout.h"
#include "cutting/lee1998.h"
#include "cutting/lms.h"
#include "helpers.h"
#include "paper_tables.h"

using namespace cl;
using namespace cl::cutting;
using namespace cl::cutting::testing;

namespace {

// Table 4 evaluated with the paper's SI variables for a given flute count and feed
// interpretation, against Table 5's calculated columns: mean and max |difference|.
struct Agreement {
  double ktMean = 0, ktMax = 0, krMean = 0, krMax = 0;
};
Agreement table4Against5(int flutes, bool perTooth) {
  Agreement a;
  for (const auto& row : kTable5) {
    const CuttingConditions& c = lee1998Test(row.test).cond;
    double f = c.feedMmMin / c.spindleRpm / (perTooth ? flutes : 1) * 1e-3;
    double rd = c.radialDepthMm * 1e-3, ad = c.axialDepthMm * 1e-3;
    const double t[10] = {1, rd, ad, f, rd * ad, f * rd, f * ad, rd * rd, ad * ad, f * f};
    double kt = 0, kr = 0;
    for (int p = 0; p < 10; ++p) kt += lee1998::kTable4A[p] * t[p], kr += lee1998::kTable4B[p] * t[p];
    double dk = std::fabs(kt / 1e10 - row.ktCalc), dr = std::fabs(kr - row.krCalc);
    a.ktMean += dk / kTable5.size(), a.krMean += dr / kTable5.size();
    a.ktMax = std::max(a.ktMax, dk), a.krMax = std::max(a.krMax, dr);
  }
  return a;
}

ModelInputs in(double d, double rd, double ad, double f, double v) { return ModelInputs{d, rd, ad, f, v}; }

}  // namespace

TEST(LmsTable4, TwoFluteSiFeedPerToothIsTheReadingThatMatchesTable5) {
  // The only reading of Table 4 that comes near Table 5: SI units, feed per tooth,
  // 2 flutes. It agrees to 2 % on average; the worst tests differ by 5-6 %, more
  // than the 3-digit rounding of Table 4 explains (docs/cutting.md, table).
  Agreement best = table4Against5(2, true);
  EXPECT_LT(best.ktMean, 0.011);
  EXPECT_LT(best.krMean, 0.011);
  EXPECT_LT(best.ktMax, 0.025);
  EXPECT_LT(best.krMax, 0.032);
  for (auto [flutes, perTooth] : {std::pair{1, true}, {3, true}, {4, true}, {2, false}}) {
    Agreement other = table4Against5(flutes, perTooth);
    EXPECT_GT(other.ktMean, 5 * best.ktMean) << flutes << " flutes, per tooth " << perTooth;
    EXPECT_GT(other.krMean, 2.5 * best.krMean) << flutes << " flutes, per tooth " << perTooth;
  }
}

TEST(LmsTable4, ConvertedModelEqualsTheSiPolynomial) {
  LmsModel m = lee1998::table4Model();
  const CuttingConditions& c = lee1998Test(1).cond;
  Coefficients k = m.predict(inputsOf(c));
  // Hand evaluation of eq 8 in SI for test 1 (RD 2 mm, AD 20 mm, f = 85/1200 mm).
  double rd = 2e-3, ad = 20e-3, f = 85.0 / 1200.0 * 1e-3;
  const double t[10] = {1, rd, ad, f, rd * ad, f * rd, f * ad, rd * rd, ad * ad, f * f};
  double kt = 0, kr = 0;
  for (int p = 0; p < 10; ++p) kt += lee1998::kTable4A[p] * t[p], kr += lee1998::kTable4B[p] * t[p];
  EXPECT_NEAR(k.ktNmm2, kt * 1e-6, 1e-9 * std::fabs(kt * 1e-6));
  EXPECT_NEAR(k.kr, kr, 1e-12);
}

TEST(LmsTable4, ShippedModelFileIsTable4) {
  auto file = loadModel(sourcePath("resources/data/lee1998_table4_lms_a.json"));
  LmsModel ref = lee1998::table4Model();
  ASSERT_EQ(file->method(), "lms-a");
  for (const auto& t : lee1998Tests().tests) {
    Coefficients a = file->predict(inputsOf(t.cond)), b = ref.predict(inputsOf(t.cond));
    EXPECT_NEAR(a.ktNmm2, b.ktNmm2, 1e-9 * std::fabs(b.ktNmm2)) << t.id;
    EXPECT_NEAR(a.kr, b.kr, 1e-12) << t.id;
  }
}

TEST(LmsFit, RecoversAKnownQuadraticExactly) {
  std::vector<double> kt = {3000, -40, 25, 9000, 1.5, -300, 80, 2.5, -0.4, -20000};
  std::vector<double> kr = {0.2, 0.01, 0.005, 1.2, -0.0004, 0.03, -0.02, 0.0003, 0.0001, -2.0};
  LmsModel truth(LmsKind::A, kt, kr);
  std::vector<FitSample> s;
  for (double rd : {2.0, 6.0, 10.0})
    for (double ad : {8.0, 12.0, 20.0})
      for (double f : {0.04, 0.07, 0.12}) s.push_back({in(16, rd, ad, f, 30), truth.predict(in(16, rd, ad, f, 30))});
  LmsModel fit = fitLms(LmsKind::A, s);
  EXPECT_EQ(fit.rank(), 10);
  EXPECT_EQ(fit.samples(), 27);
  for (std::size_t p = 0; p < kt.size(); ++p) {
    EXPECT_NEAR(fit.kt()[p], kt[p], 1e-7 * std::max(1.0, std::fabs(kt[p]))) << LmsModel::termName(static_cast<int>(p));
    EXPECT_NEAR(fit.kr()[p], kr[p], 1e-9 * std::max(1.0, std::fabs(kr[p]))) << LmsModel::termName(static_cast<int>(p));
  }
}

TEST(LmsFit, LmsBRecoversDiameterAndSpeedTerms) {
  std::vector<double> kt = {3000, -40, 25, 9000, 1.5, -300, 80, 2.5, -0.4, -20000, -35, 12};
  std::vector<double> kr = {0.2, 0.01, 0.005, 1.2, -0.0004, 0.03, -0.02, 0.0003, 0.0001, -2.0, 0.004, -0.002};
  LmsModel truth(LmsKind::B, kt, kr);
  std::vector<FitSample> s;
  for (double rd : {2.0, 6.0, 10.0})
    for (double ad : {12.0, 16.0, 20.0})
      for (double f : {0.05, 0.08, 0.1})
        for (double d : {16.0, 20.0})
          for (double v : {30.0, 45.0}) s.push_back({in(d, rd, ad, f, v), truth.predict(in(d, rd, ad, f, v))});
  LmsModel fit = fitLms(LmsKind::B, s);
  EXPECT_EQ(fit.rank(), 12);
  for (std::size_t p = 0; p < kt.size(); ++p) {
    EXPECT_NEAR(fit.kt()[p], kt[p], 1e-7 * std::max(1.0, std::fabs(kt[p]))) << p;
    EXPECT_NEAR(fit.kr()[p], kr[p], 1e-9 * std::max(1.0, std::fabs(kr[p]))) << p;
  }
}

TEST(LmsFit, TableOneConditionsAreRankDeficientButStillExact) {
  // Only two axial depths: AD^2 = 32 AD - 240 on the data, so the design has rank 9.
  // The minimum-norm solution still reproduces data that a quadratic generated.
  LmsModel truth = lee1998::table4Model();
  std::vector<FitSample> s;
  for (const auto& c : lee1998::table1Conditions()) s.push_back({inputsOf(c), truth.predict(inputsOf(c))});
  LmsModel fit = fitLms(LmsKind::A, s);
  EXPECT_EQ(fit.rank(), 9);
  for (const auto& x : s) {
    Coefficients k = fit.predict(x.in);
    EXPECT_NEAR(k.ktNmm2, x.k.ktNmm2, 1e-6 * std::fabs(x.k.ktNmm2));
    EXPECT_NEAR(k.kr, x.k.kr, 1e-9);
  }
}

TEST(LmsFit, LmsBFitsThePublishedCoefficientsAtLeastAsWellAsLmsA) {
  // LMS B contains every term of LMS A: its least-squares residual cannot be larger.
  PreparedTests data = prepareTests(lee1998Tests().tests);
  ASSERT_EQ(data.samples.size(), 18u);
  auto sse = [&](const LmsModel& m, bool kt) {
    double s = 0;
    for (const auto& x : data.samples) {
      Coefficients k = m.predict(x.in);
      double d = kt ? k.ktNmm2 - x.k.ktNmm2 : k.kr - x.k.kr;
      s += d * d;
    }
    return s;
  };
  LmsModel a = fitLms(LmsKind::A, data.samples), b = fitLms(LmsKind::B, data.samples);
  EXPECT_LE(sse(b, true), sse(a, true) * (1 + 1e-9));
  EXPECT_LE(sse(b, false), sse(a, false) * (1 + 1e-9));
  EXPECT_LT(sse(b, true), 0.5 * sse(a, true));  // diameter matters: the 20 mm tests have higher K_T
}

TEST(LmsFit, NoSamplesIsAnError) {
  EXPECT_EQ(errorOf([] { fitLms(LmsKind::A, {}); }), "error: a least-squares fit needs at least one test");
}

TEST(LmsFile, RoundTripPredictsTheSame) {
  PreparedTests data = prepareTests(lee1998Tests().tests);
  LmsModel b = fitLms(LmsKind::B, data.samples);
  auto doc = JsonDoc::parse(b.toJson().dump(2), "b.json");
  auto back = modelFromJson(doc->root());
  ASSERT_EQ(back->method(), "lms-b");
  for (const auto& x : data.samples) {
    EXPECT_EQ(back->predict(x.in).ktNmm2, b.predict(x.in).ktNmm2);
    EXPECT_EQ(back->predict(x.in).kr, b.predict(x.in).kr);
  }
}

TEST(LmsFile, BadFilesGiveLocatedErrors) {
  auto err = [](const std::string& text) {
    return errorOf([&] { modelFromJson(JsonDoc::parse(text, "m.json")->root()); });
  };
  std::string head = R"({"format": "contourlab.cutting_model", "version": 1, "method": "lms-a",)";
  std::string ten = "[1,2,3,4,5,6,7,8,9,10]";
  EXPECT_EQ(err(head + "\n \"kt_n_per_mm2\": [1, 2], \"kr\": " + ten + "}"),
            "error: m.json:2:18: kt_n_per_mm2 must have 10 coefficients, not 2");
  EXPECT_EQ(err(head + "\n \"kt_n_per_mm2\": " + ten + "}"), "error: m.json:1:1: missing key 'kr' in (top level)");
  EXPECT_EQ(err(head + " \"kt_n_per_mm2\": " + ten + ", \"kr\": " + ten + ",\n \"gain\": 2}"),
            "error: m.json:2:2: unknown key 'gain' at the top level (allowed: format version method units terms "
            "kt_n_per_mm2 kr rank samples source)");
  EXPECT_EQ(err(R"({"format": "x", "version": 1, "method": "lms-a"})"),
            "error: m.json:1:12: format must be \"contourlab.cutting_model\" (not a ContourLab cutting model)");
  EXPECT_EQ(err(R"({"format": "contourlab.cutting_model", "version": 1, "method": "poly"})"),
            "error: m.json:1:64: method = \"poly\" is not one of lms-a, lms-b or nn");
  EXPECT_EQ(err(R"({"format": "contourlab.cutting_model", "version": 2, "method": "lms-a"})"),
            "error: m.json:1:51: version 2 is not supported (only 1)");
}
