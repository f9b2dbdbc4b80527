// Whole-engine throughput: samples per second of a simulation run.
#include <benchmark/benchmark.h>

#include <string>

#include "io/scenario_io.h"
#include "sim/simulation.h"

namespace {

cl::io::LoadedScenario circleScenario(const std::string& controller, double turns) {
  std::string text = R"({"name": "bench", "sampling_time_s": 0.001,
    "path": {"type": "circle", "center": [0, 0], "radius": 10, "turns": )" +
                     std::to_string(turns) + R"(},
    "feed": {"rate_mm_s": 62},
    "axes": {
      "x": {"plant": {"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10.0},
            "controller": {"type": "pid", "kp": 5, "ki": 1, "kd": 0.1}},
      "y": {"plant": {"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5},
            "controller": {"type": "pid", "kp": 5, "ki": 1, "kd": 0.1}}})" +
                     controller + "}";
  return cl::io::readScenarioText(text, "bench.json");
}

// 2-axis PID on a circle with the exact real contour error every sample (issue 2
// target: >= 2,000,000 samples/s on one core).
void BM_Sim_PidCircle(benchmark::State& state) {
  auto ls = circleScenario("", 20);  // ~20,000 samples
  cl::SimOptions opt;
  std::size_t n = 0;
  for (auto _ : state) {
    cl::SimResult r = cl::simulate(ls.scenario, *ls.path, opt);
    n = r.metrics.samples;
    benchmark::DoNotOptimize(r.metrics.contour.ise);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.counters["samples"] = static_cast<double>(n);
}
BENCHMARK(BM_Sim_PidCircle)->Unit(benchmark::kMillisecond);

// The same with the knot-point CCC in the loop and all six models compared.
void BM_Sim_CccCircleAllModels(benchmark::State& state) {
  auto ls = circleScenario(R"(, "contour": {"estimator": "knot_point", "controller": {"type": "ccc", "gain": 1}},
    "compare_estimators": ["tangent", "circle", "velocity", "vector_estimate", "knot_point", "parametric"])",
                           20);
  std::size_t n = 0;
  for (auto _ : state) {
    cl::SimResult r = cl::simulate(ls.scenario, *ls.path);
    n = r.metrics.samples;
    benchmark::DoNotOptimize(r.metrics.contour.ise);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_Sim_CccCircleAllModels)->Unit(benchmark::kMillisecond);

}  // namespace
