// Toolpath import: the G-code interpreter alone, and interpreter + path
// (makeComposite) on generated G1/G2/G3 programs of growing size, so that the
// time per line can be checked to stay flat (linear growth). The target is
// 1,000,000 lines parsed and built in <= 1.5 s with <= 400 MB peak memory.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gcode/csv_reader.h"
#include "gcode/gcode.h"
#include "gcode/path_build.h"
#include "gcode/summary.h"

namespace {

// A meander of lines, R arcs and I/J arcs with three-decimal coordinates,
// about 22 bytes per line, no point visited twice.
std::string meander(long lines) {
  std::string s = "G21 G90 G17 F1200\nG0 X0 Y0 Z0\n";
  s.reserve(static_cast<std::size_t>(lines) * 24 + 64);
  char buf[64];
  double x = 0.0;
  for (long k = 0; k < lines; ++k) {
    double y = (k / 3) % 2 ? 1.5 : 0.0;
    switch (k % 3) {
      case 0:
        x += 1.25;
        std::snprintf(buf, sizeof buf, "G1 X%.3f Y%.3f\n", x, y);
        break;
      case 1:
        x += 2.0;
        std::snprintf(buf, sizeof buf, "G2 X%.3f Y%.3f R1.0\n", x, y);
        break;
      default:
        x += 2.0;
        std::snprintf(buf, sizeof buf, "G3 X%.3f Y%.3f I1.0 J0\n", x, y);
        break;
    }
    s += buf;
  }
  return s;
}

const std::string& program(long lines) {
  static std::string cache;
  static long cachedLines = -1;
  if (cachedLines != lines) {
    cache = meander(lines);
    cachedLines = lines;
  }
  return cache;
}

void BM_GcodeInterpret(benchmark::State& state) {
  const std::string& text = program(state.range(0));
  for (auto _ : state) {
    cl::gcode::Program p = cl::gcode::readGcode(text, "bench.ngc");
    benchmark::DoNotOptimize(p.moves.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_GcodeInterpret)->Arg(100'000)->Arg(300'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

void BM_GcodeInterpretAndBuildPath(benchmark::State& state) {
  const std::string& text = program(state.range(0));
  for (auto _ : state) {
    cl::gcode::Program p = cl::gcode::readGcode(text, "bench.ngc");
    auto path = cl::gcode::buildPath(p, {});
    benchmark::DoNotOptimize(path.get());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_GcodeInterpretAndBuildPath)->Arg(100'000)->Arg(300'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

void BM_GcodeSummary(benchmark::State& state) {
  cl::gcode::Program p = cl::gcode::readGcode(program(state.range(0)), "bench.ngc");
  for (auto _ : state) {
    cl::gcode::Summary s = cl::gcode::summarize(p, 100.0);
    benchmark::DoNotOptimize(s.feedLength);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_GcodeSummary)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

// Expressions and a loop: the interpreter's cost per evaluated block.
void BM_GcodeLoopWithExpressions(benchmark::State& state) {
  std::string text =
      "G21 F600\n#1 = 0\no1 while [#1 LT " + std::to_string(state.range(0)) +
      "]\n  G1 X[#1 * 0.01] Y[SIN[#1 * 0.5] * 10]\n  #1 = [#1 + 1]\no1 endwhile\n";
  for (auto _ : state) {
    cl::gcode::Program p = cl::gcode::readGcode(text, "loop.ngc");
    benchmark::DoNotOptimize(p.moves.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_GcodeLoopWithExpressions)->Arg(100'000)->Unit(benchmark::kMillisecond);

void BM_CsvSpline(benchmark::State& state) {
  std::string text;
  char buf[64];
  for (long i = 0; i < state.range(0); ++i) {
    std::snprintf(buf, sizeof buf, "%.4f,%.4f\n", i * 0.1, std::sin(i * 0.01) * 5);
    text += buf;
  }
  cl::gcode::CsvOptions o;
  o.spline = true;
  for (auto _ : state) {
    cl::gcode::Program p = cl::gcode::readCsvText(text, "bench.csv", o);
    benchmark::DoNotOptimize(p.splines.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CsvSpline)->Arg(100'000)->Unit(benchmark::kMillisecond);

// What `gcode --summary` does on a 200,000-move G1/G2/G3 program (issue 11: the
// whole process in <= 0.2 s): read, summarize, build the simulation path.
void BM_GcodeSummaryCommand200k(benchmark::State& state) {
  const std::string& text = program(200'000);
  for (auto _ : state) {
    cl::gcode::Program p = cl::gcode::readGcode(text, "bench.ngc");
    cl::gcode::Summary s = cl::gcode::summarize(p, 100.0);
    auto path = cl::gcode::buildPath(p, {});
    benchmark::DoNotOptimize(s.feedLength);
    benchmark::DoNotOptimize(path.get());
  }
  state.SetItemsProcessed(state.iterations() * 200'000);
}
BENCHMARK(BM_GcodeSummaryCommand200k)->Unit(benchmark::kMillisecond);

// Nested 'o if' blocks: the O-word index must stay linear in the depth (the time
// per block flat from 10,000 to 100,000; it once grew with the depth).
void BM_GcodeNestedIfs(benchmark::State& state) {
  std::string text;
  long n = state.range(0);
  for (long i = 0; i < n; ++i) text += "o" + std::to_string(i) + " if [1]\n";
  text += "G1 X1 F60\n";
  for (long i = n - 1; i >= 0; --i) text += "o" + std::to_string(i) + " endif\n";
  for (auto _ : state) {
    cl::gcode::Program p = cl::gcode::readGcode(text, "nested.ngc");
    benchmark::DoNotOptimize(p.moves.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_GcodeNestedIfs)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);

}  // namespace
