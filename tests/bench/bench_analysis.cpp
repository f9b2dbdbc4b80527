// Circular-test analysis beyond the simulation (issue 14 target: <= 20 ms for a
// 2-direction test at R 50 mm, 1 kHz): the combined ballbar preset is simulated once
// outside the timing loop; the loop times cutting the data arcs out of both traces,
// the figures of each direction and both, the minimum-zone circles and the diagnosis.
#include <benchmark/benchmark.h>

#include <string>

#include "ballbar/circular_test.h"
#include "io/scenario_io.h"

namespace {

// state.range(0): feed in mm/min (300: the preset, 63 s per direction; 1000: a
// common ballbar feed, 19 s per direction).
void BM_Ballbar_AnalyseCombined(benchmark::State& state) {
  auto ls = cl::io::readScenarioFile(std::string(CONTOURLAB_SOURCE_DIR) +
                                     "/resources/scenarios/ballbar/combined.json");
  ls.scenario.feed.set("rate_mm_s", static_cast<double>(state.range(0)) / 60.0);
  cl::analysis::CircularTestResult r =
      cl::analysis::runCircularTest(ls.scenario, cl::analysis::circularTestSpec(ls.scenario));
  std::size_t n = 0;
  for (const auto& run : r.runs) n += run.p.size();
  for (auto _ : state) {
    cl::analysis::analyseCircularTest(r);
    benchmark::DoNotOptimize(r.report.Gb);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.counters["samples"] = static_cast<double>(n);
}
BENCHMARK(BM_Ballbar_AnalyseCombined)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
