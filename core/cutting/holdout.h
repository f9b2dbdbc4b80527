// Force errors of coefficient models and the hold-out study of seed 003 Tables 8-10:
// omit N random tests from the training set, fit LMS A, LMS B and K independently
// initialised nets on the rest, and report the average error (%) of Fx and Fy of
// each over all tests (the paper's measure) and over the omitted ones.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cutting/identify.h"
#include "cutting/lms.h"
#include "cutting/mlp.h"
#include "cutting/test_data.h"

namespace cl::cutting {

// Tests split by identification: those with a physical (K_T, K_R) become training
// samples; the others are listed with the reason and take no further part.
struct PreparedTests {
  std::vector<CuttingTest> tests;       // physical ones
  std::vector<FitSample> samples;       // same order as tests
  std::vector<std::string> excluded;    // ids of the others
  std::vector<std::string> reasons;     // why, same order as excluded
};
PreparedTests prepareTests(const std::vector<CuttingTest>& tests);

struct TestPrediction {
  Coefficients identified;  // from the test's forces
  Coefficients predicted;   // by the model
  Forces predictedForces;   // averageForces() with the predicted coefficients
  double fxErrPct = 0.0;    // 100 |Fx_model - Fx_test| / |Fx_test|
  double fyErrPct = 0.0;
};
std::vector<TestPrediction> predictTests(const CoefficientModel& model, const PreparedTests& data);

// Mean errors (%) over the tests where `use` is true (all if empty); a test whose
// measured component is exactly 0 has no relative error and is left out of it.
struct ErrorSummary {
  double fxPct = 0.0;
  double fyPct = 0.0;
  int tests = 0;
};
ErrorSummary summarize(const std::vector<TestPrediction>& p, const std::vector<bool>& use = {});

struct HoldoutOptions {
  int omit = 0;     // tests left out of training
  int repeats = 1;  // independently initialised nets (0: least squares only)
  std::uint64_t seed = 1;  // draws the omitted tests and the nets' initial weights
  MlpOptions mlp;          // mlp.seed is replaced per net
  // Called after each net with (done, total); returning false cancels (throws cl::Cancelled).
  std::function<bool(int, int)> progress;
};

struct NetResult {
  std::uint64_t seed = 0;
  ErrorSummary all, omitted;
  MlpTrainReport training;
};

struct HoldoutResult {
  std::vector<std::string> omitted;  // ids, in the order drawn
  int trainedOn = 0;
  ErrorSummary lmsA, lmsB, lmsAOmitted, lmsBOmitted;
  std::vector<NetResult> nets;
  ErrorSummary netAverage, netAverageOmitted;  // means over the nets
  std::shared_ptr<LmsModel> lmsAModel, lmsBModel;  // fitted on the kept tests
  std::shared_ptr<MlpModel> bestNet;               // lowest training error; null without nets
};

// Throws InputError if omit leaves fewer than 2 training tests.
HoldoutResult runHoldout(const PreparedTests& data, const HoldoutOptions& opt);

// Seed of net k (0-based) of a study: a splitmix64 step, so nets differ in every bit.
std::uint64_t netSeed(std::uint64_t studySeed, int k);

}  // namespace cl::cutting
