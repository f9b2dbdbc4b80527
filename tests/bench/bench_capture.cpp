// Captures (issue 12 targets): 10^6 rows read in <= 0.5 s; 100,000 samples of a
// two-axis recording identified (type-1, closed loop through the PID) in <= 2 s.
#include <benchmark/benchmark.h>

#include <charconv>
#include <string>

#include "capture/capture_reader.h"
#include "capture/identify.h"
#include "io/scenario_io.h"
#include "sim/simulation.h"

namespace {

// A CSV as a controller would write it: t, commanded and actual X/Y, drive inputs,
// one unused column; 10^6 rows (~75 MB).
const std::string& millionRows() {
  static const std::string text = [] {
    std::string s = "t,xr,yr,x,y,ux,uy,note\n";
    s.reserve(80'000'000);
    char b[32];
    auto put = [&](double v) {
      auto r = std::to_chars(b, b + sizeof b, v, std::chars_format::general, 10);
      s.append(b, r.ptr);
    };
    for (int k = 0; k < 1'000'000; ++k) {
      double t = k * 1e-3;
      put(t), s += ',', put(10.0 + 0.062 * k * 0.123), s += ',', put(-3.0 + 1e-5 * k), s += ',';
      put(10.0 + 0.062 * k * 0.123 - 0.0012), s += ',', put(-3.0 + 1e-5 * k + 0.0003), s += ',';
      put(0.25 + 1e-7 * k), s += ',', put(-0.125), s += ",ok\n";
    }
    return s;
  }();
  return text;
}

void BM_Capture_ReadMillionRows(benchmark::State& state) {
  const std::string& text = millionRows();
  cl::capture::CaptureSpec spec;
  spec.file = "bench.csv";
  std::size_t n = 0;
  for (auto _ : state) {
    cl::capture::CaptureData d = cl::capture::parseCapture(text, spec);
    n = d.size();
    benchmark::DoNotOptimize(d.pos[0].data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_Capture_ReadMillionRows)->Unit(benchmark::kMillisecond);

cl::capture::LoadedCapture recorded100k(bool withU) {
  // 98.5 turns of a 10 mm circle at 62 mm/s: 100,000 samples at 1 ms.
  std::string text = R"({"name": "bench identify", "sampling_time_s": 0.001,
    "path": {"type": "circle", "center": [0, 0], "radius": 10, "turns": 98.5},
    "feed": {"rate_mm_s": 62},
    "axes": {
      "x": {"plant": {"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10.0},
            "controller": {"type": "pid", "kp": 5, "kd": 0.1}},
      "y": {"plant": {"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5},
            "controller": {"type": "pid", "kp": 5, "kd": 0.1}}}})";
  auto ls = cl::io::readScenarioText(text, "bench.json");
  cl::SimResult r = cl::simulate(ls.scenario, *ls.path);
  cl::capture::LoadedCapture c;
  c.name = "bench";
  c.data.naxes = 2;
  c.data.hasU = withU;
  c.data.t = r.trace.t;
  c.data.nominalT = 0.001;
  for (int a = 0; a < 2; ++a) {
    c.data.ref[a] = r.trace.ref[a];
    c.data.pos[a] = r.trace.meas[a];
    if (withU) c.data.u[a] = r.trace.u[a];
    c.axes.push_back(ls.scenario.axes[a]);
    c.axisHasPlant.push_back(false);
  }
  c.data.line.assign(r.trace.size(), 1);
  return c;
}

void BM_Capture_Identify100k(benchmark::State& state) {
  static const cl::capture::LoadedCapture closed = recorded100k(false), open = recorded100k(true);
  const cl::capture::LoadedCapture& c = state.range(0) ? open : closed;
  cl::capture::IdentifyOptions opt;
  for (auto _ : state) {
    cl::capture::Identification id = cl::capture::identify(c, opt);
    benchmark::DoNotOptimize(id.axes[0].params[0]);
  }
  state.counters["samples"] = static_cast<double>(c.data.size());
}
// Arg 0: closed loop through the controller; 1: open loop on the recorded u.
BENCHMARK(BM_Capture_Identify100k)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
