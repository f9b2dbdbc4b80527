// Cost of the exact loop analysis (core/frequency/loop.h): the margins of every axis of
// a 3-axis scenario (the optimiser's margin constraints evaluate this per trial and the
// GUI's Tuning dock per slider move), one Bode grid, and one point of L.
#include <benchmark/benchmark.h>

#include <string>

#include "frequency/loop.h"
#include "io/scenario_io.h"

namespace {

const cl::Scenario& threeAxes() {
  static const cl::Scenario s = cl::io::readScenarioText(R"({"name": "bench", "sampling_time_s": 0.001,
    "path": {"type": "helix", "center": [0, 0], "radius": 10, "pitch": 1, "turns": 1, "ccw": true},
    "feed": {"rate_mm_s": 62},
    "axes": {"x": {"plant": {"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10, "current_lag_s": 0.002},
                   "controller": {"type": "pid", "kp": 5, "ki": 2, "kd": 0.1, "derivative_filter_s": 0.002}},
             "y": {"plant": {"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5},
                   "controller": {"type": "pd", "kp": 5, "kd": 0.1}},
             "z": {"plant": {"type": "mass_friction", "mass_kg": 0.65, "viscous": 0.01, "coulomb_n": 4},
                   "controller": {"type": "pid", "kp": 5, "ki": 20, "kd": 0.01}}}})").scenario;
  return s;
}

// axisMargins() of three axes: builds the models (ZOH exponentials) and root-finds.
void BM_FrequencyAxisMargins3(benchmark::State& state) {
  const cl::Scenario& s = threeAxes();
  for (auto _ : state) benchmark::DoNotOptimize(cl::freq::axisMargins(s));
}
BENCHMARK(BM_FrequencyAxisMargins3)->Unit(benchmark::kMicrosecond);

// The margins of one prepared loop (what a live slider recomputes).
void BM_FrequencyMarginsOneLoop(benchmark::State& state) {
  const cl::freq::LoopModel m = cl::freq::loopModel(threeAxes(), 0);
  for (auto _ : state) benchmark::DoNotOptimize(cl::freq::margins(m));
}
BENCHMARK(BM_FrequencyMarginsOneLoop)->Unit(benchmark::kMicrosecond);

// One open-loop point L(e^{jwT}) (a complex 3x3 solve and the PID's z-transfer).
void BM_FrequencyOpenLoopPoint(benchmark::State& state) {
  const cl::freq::LoopModel m = cl::freq::loopModel(threeAxes(), 0);
  double w = 10.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.open(w));
    w = w < 3000 ? w * 1.001 : 10.0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FrequencyOpenLoopPoint);

// bode.csv of the three axes at 400 points.
void BM_FrequencyBodeCsv400(benchmark::State& state) {
  const cl::freq::FrequencyReport r = cl::freq::analyseScenario(threeAxes());
  const auto grid = cl::freq::logGridHz(0.1, 500.0, 400);
  for (auto _ : state) benchmark::DoNotOptimize(cl::freq::bodeCsv(r, grid));
}
BENCHMARK(BM_FrequencyBodeCsv400)->Unit(benchmark::kMicrosecond);

}  // namespace
