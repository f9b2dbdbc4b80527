// Whole-engine throughput: samples per second of a simulation run.
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>

#include "io/results_io.h"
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

// Issue 11 item 4: the run of tests/bench/whole_process.sh inside the process --
// a 100-turn circle (R 10 mm, 62 mm/s, T 1 ms, 101,343 samples), CCC on the
// tangent model. Without a trace nothing is stored per sample.
cl::io::LoadedScenario cccTangent(double turns) {
  return circleScenario(R"(, "contour": {"estimator": "tangent", "controller": {"type": "ccc", "gain": 1}})", turns);
}

void BM_Sim_CccTangent100Turns_NoTrace(benchmark::State& state) {
  auto ls = cccTangent(100);
  cl::SimOptions opt;
  opt.recordTrace = false;
  std::size_t n = 0;
  for (auto _ : state) {
    cl::SimResult r = cl::simulate(ls.scenario, *ls.path, opt);
    n = r.metrics.samples;
    benchmark::DoNotOptimize(r.metrics.contour.ise);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.counters["samples"] = static_cast<double>(n);
}
BENCHMARK(BM_Sim_CccTangent100Turns_NoTrace)->Unit(benchmark::kMillisecond);

// The same recording the trace and writing trace.csv (to memory), as `run` does.
void BM_Sim_CccTangent100Turns_TraceCsv(benchmark::State& state) {
  auto ls = cccTangent(100);
  std::size_t n = 0, bytes = 0;
  for (auto _ : state) {
    cl::SimResult r = cl::simulate(ls.scenario, *ls.path);
    std::ostringstream os;
    cl::io::writeTraceCsv(os, r.trace);
    n = r.metrics.samples;
    bytes = os.str().size();
    benchmark::DoNotOptimize(bytes);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.counters["csv_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_Sim_CccTangent100Turns_TraceCsv)->Unit(benchmark::kMillisecond);

// trace.csv alone: 101,343 rows of shortest round-trip numbers (std::to_chars).
void BM_WriteTraceCsv(benchmark::State& state) {
  auto ls = cccTangent(100);
  const cl::SimResult r = cl::simulate(ls.scenario, *ls.path);
  for (auto _ : state) {
    std::ostringstream os;
    cl::io::writeTraceCsv(os, r.trace);
    benchmark::DoNotOptimize(os.str().size());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * r.trace.size()));
}
BENCHMARK(BM_WriteTraceCsv)->Unit(benchmark::kMillisecond);

// An optimiser's pattern: many short runs (one turn, 1,015 samples) into one
// reused workspace, metrics only.
void BM_Sim_SmallRunsInAWorkspace(benchmark::State& state) {
  auto ls = cccTangent(1);
  cl::SimOptions opt;
  opt.recordTrace = false;
  cl::SimWorkspace ws;
  for (auto _ : state) {
    cl::SimResult r = cl::simulate(ls.scenario, *ls.path, opt, ws);
    benchmark::DoNotOptimize(r.metrics.contour.ise);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_Sim_SmallRunsInAWorkspace)->Unit(benchmark::kMicrosecond);

}  // namespace
