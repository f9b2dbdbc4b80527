// The neuro-contouring controller (seed 000): the learning run of Table 3 (50 passes
// of the R = 10 mm circle at 5 m/min, 754 samples a pass; issue 4 target <= 0.5 s),
// the same with the PID loop alone for comparison, and one controller sample
// (forward pass + back-propagation + momentum step) on its own.
#include <benchmark/benchmark.h>

#include <string>

#include "control/neuro/neuro_controller.h"
#include "io/scenario_io.h"
#include "sim/simulation.h"

namespace {

std::string presetFile(const char* name) {
  return std::string(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios/papers/" + name;
}

void runPreset(benchmark::State& state, const char* name) {
  auto ls = cl::io::readScenarioFile(presetFile(name));
  std::size_t n = 0, passes = 0;
  for (auto _ : state) {
    cl::SimResult r = cl::simulate(ls.scenario, *ls.path);
    n = r.metrics.samples;
    passes = r.metrics.iterations.size();
    benchmark::DoNotOptimize(r.metrics.contour.ise);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n * passes));
  state.counters["samples"] = static_cast<double>(n * passes);
}

// seed 000 Table 3, 50 passes with the net learning every sample.
void BM_Neuro_CircleFiftyPasses(benchmark::State& state) { runPreset(state, "seed000_table3_circle_nn50.json"); }
BENCHMARK(BM_Neuro_CircleFiftyPasses)->Unit(benchmark::kMillisecond);

// One pass of the PID loop alone on the same circle (the cost without the net).
void BM_Neuro_CirclePidOnly(benchmark::State& state) { runPreset(state, "seed000_table3_circle_pid.json"); }
BENCHMARK(BM_Neuro_CirclePidOnly)->Unit(benchmark::kMillisecond);

// One controller sample: inputs, forward pass, gradient and momentum step, 8-5-2 net.
void BM_Neuro_ControllerSample(benchmark::State& state) {
  cl::neuro::NeuroSettings st;
  st.hidden = static_cast<int>(state.range(0));
  cl::neuro::NeuroController c(st);
  c.reset(cl::ContourControllerContext{1e-3, 2, nullptr}, false);
  cl::SampleState s;
  cl::ContourEstimate e;
  e.dir = cl::Vec3(-0.6, 0.8, 0);
  int k = 0;
  for (auto _ : state) {
    s.k = k;
    s.t = k * 1e-3;
    s.ref = cl::Vec3(0.01 * k, 0.02 * k, 0);
    s.pos = s.ref - cl::Vec3(0.03, -0.02, 0);
    s.err = s.ref - s.pos;
    e.eps = 0.01;
    s.lastInput = cl::Vec3(1, 2, 0);
    benchmark::DoNotOptimize(c.correct(s, e).output);
    if (++k == 100000) {  // stay on a bounded path
      k = 0;
      c.reset(cl::ContourControllerContext{1e-3, 2, nullptr}, true);
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Neuro_ControllerSample)->Arg(5)->Arg(20);

}  // namespace
