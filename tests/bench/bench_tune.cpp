// The optimiser (issue 13 item 7): one evaluation of a 1,000-sample circle
// (target <= 0.5 ms), the same with the margin constraint's exact loop analysis,
// and a whole 500-evaluation tune.
#include <benchmark/benchmark.h>

#include <string>

#include "tune/evaluate.h"
#include "tune/optimise.h"
#include "tune/tune.h"

namespace {

// seed 001 Table 5: CCC with the knot-point model on the R 10 circle at 62 mm/s,
// 1,015 samples; the two axes' PD gains and the CCC gain as variables.
cl::tune::TuneSpec circleSpec(const std::string& extra) {
  const std::string text = std::string("{\"scenarios\": [\"") + CONTOURLAB_SOURCE_DIR +
                           R"(/resources/scenarios/papers/seed001_table5_circle_ccc.json"],
    "variables": [{"key": "axes.x.controller.kp", "min": 1, "max": 50, "log": true},
                  {"key": "axes.x.controller.kd", "min": 0.001, "max": 1, "log": true},
                  {"key": "axes.y.controller.kp", "min": 1, "max": 50, "log": true},
                  {"key": "axes.y.controller.kd", "min": 0.001, "max": 1, "log": true},
                  {"key": "contour.controller.gain", "min": 1, "max": 200, "log": true}],
    "objective": "peak")" + extra + "}";
  return cl::tune::readTune(*cl::JsonDoc::parse(text, "bench.tune.json"));
}

void evaluations(benchmark::State& state, const std::string& extra) {
  const cl::tune::TuneSpec spec = circleSpec(extra);
  cl::tune::Evaluator ev(spec, 1);
  // Alternate two points so that nothing cached from the last evaluation applies.
  const std::vector<double> a = {5, 0.1, 5, 0.1, 20}, b = {6, 0.12, 6, 0.12, 25};
  bool flip = false;
  for (auto _ : state) {
    const cl::tune::Evaluation e = ev.evaluate(flip ? a : b, false);
    flip = !flip;
    benchmark::DoNotOptimize(e.objective);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_Tune_EvaluateCircle(benchmark::State& state) { evaluations(state, ""); }
BENCHMARK(BM_Tune_EvaluateCircle)->Unit(benchmark::kMicrosecond);

void BM_Tune_EvaluateCircleWithMargins(benchmark::State& state) {
  evaluations(state, R"(, "constraints": {"phase_margin_deg": 45})");
}
BENCHMARK(BM_Tune_EvaluateCircleWithMargins)->Unit(benchmark::kMicrosecond);

// A whole tune of 500 evaluations (Nelder-Mead does not stop early here), two starts.
void BM_Tune_500Evaluations(benchmark::State& state) {
  cl::tune::TuneSpec spec = circleSpec(R"(, "algorithm": "neldermead", "max_evaluations": 500, "starts": 2)");
  for (auto _ : state) {
    const cl::tune::TuneResult r = cl::tune::runTune(spec);
    benchmark::DoNotOptimize(r.best.objective);
    state.counters["evaluations"] = r.evaluations;
  }
}
BENCHMARK(BM_Tune_500Evaluations)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
