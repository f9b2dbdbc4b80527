// Cutting-force workbench (seed 003): the force model in the simulation's inner
// loop and the neural-network fit the GUI runs on demand.
#include <benchmark/benchmark.h>

#include <numbers>

#include "cutting/cutting_disturbance.h"
#include "cutting/holdout.h"
#include "cutting/lee1998.h"

using namespace cl::cutting;

// One spindle revolution, 50 axial discs x 4 flutes x 360 angle steps (eqs 5-7).
static void BM_CuttingRevolution_50discs_4flutes_360steps(benchmark::State& state) {
  CuttingConditions c;
  c.flutes = 4;
  c.radialDepthMm = 6;
  EndMillGeometry g(c, 50);
  Coefficients k{4047, 0.5076};
  const double f = c.feedPerToothMm();
  const double dtheta = 2 * std::numbers::pi / 360;
  for (auto _ : state) {
    double sx = 0, sy = 0;
    for (int s = 0; s < 360; ++s) {
      Forces fr = g.forces(dtheta * s, k, f);
      sx += fr.fx;
      sy += fr.fy;
    }
    benchmark::DoNotOptimize(sx);
    benchmark::DoNotOptimize(sy);
  }
  state.SetItemsProcessed(state.iterations() * 50 * 4 * 360);
}
BENCHMARK(BM_CuttingRevolution_50discs_4flutes_360steps)->Unit(benchmark::kMicrosecond);

// The same through forceSeries (what `cutting forces` runs), output vector reused.
static void BM_CuttingForceSeries_1rev(benchmark::State& state) {
  CuttingConditions c;
  c.flutes = 4;
  c.radialDepthMm = 6;
  std::vector<ForceSample> out;
  for (auto _ : state) {
    forceSeries(c, Coefficients{4047, 0.5076}, 50, 360, 1, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_CuttingForceSeries_1rev)->Unit(benchmark::kMicrosecond);

// One call of the simulation disturbance (20 discs x 2 flutes), fixed coefficients.
static void BM_CuttingDisturbanceForce(benchmark::State& state) {
  auto doc = cl::JsonDoc::parse(R"({"kt_n_per_mm2": 4047, "kr": 0.5076})", "bench.json");
  cl::CuttingDisturbance d(doc->root(), "");
  double t = 0;
  for (auto _ : state) {
    Eigen::Vector2d F = d.force(t, Eigen::Vector2d(0.6, 0.8), 1.4);
    benchmark::DoNotOptimize(F);
    t += 1e-3;
  }
}
BENCHMARK(BM_CuttingDisturbanceForce);

// The 74-test set of the paper's size: its 18 published tests plus 56 synthetic
// tests on Table 1's conditions from the Table 4 model.
static std::vector<FitSample> seventyFour() {
  static const std::vector<FitSample> s = [] {
    TestSet set = loadTestsCsv(std::string(CONTOURLAB_SOURCE_DIR) + "/resources/data/cutting_tests_lee1998.csv");
    auto tests = set.tests;
    auto syn = lee1998::syntheticTests(lee1998::table4Model(), set.tests, 56, 7);
    tests.insert(tests.end(), syn.begin(), syn.end());
    return prepareTests(tests).samples;
  }();
  return s;
}

// An NN fit with 30 hidden neurons to convergence (default target and epoch limit).
static void BM_CuttingNnFit_74tests_30hidden(benchmark::State& state) {
  auto samples = seventyFour();
  MlpOptions o;
  o.hidden = 30;
  int epochs = 0;
  bool converged = true;
  for (auto _ : state) {
    MlpTrainReport r;
    MlpModel net = fitMlp(samples, o, &r);
    benchmark::DoNotOptimize(net);
    epochs = r.epochs;
    converged = converged && r.converged;
  }
  state.counters["tests"] = static_cast<double>(samples.size());
  state.counters["epochs"] = epochs;
  state.counters["converged"] = converged ? 1 : 0;
}
BENCHMARK(BM_CuttingNnFit_74tests_30hidden)->Unit(benchmark::kMillisecond)->Iterations(3);

// One training epoch of the same set (forward and backward pass, update).
static void BM_CuttingNnEpoch_74tests_30hidden(benchmark::State& state) {
  auto samples = seventyFour();
  MlpOptions o;
  o.maxEpochs = 1;
  MlpModel net(o, samples);
  for (auto _ : state) {
    MlpTrainReport r = net.train(samples, o);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_CuttingNnEpoch_74tests_30hidden)->Unit(benchmark::kMicrosecond);
