// Scenario-file handling: parsing with position indexing.
#include <benchmark/benchmark.h>

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "io/results_io.h"
#include "util/json_doc.h"

static void BM_JsonDocParse_10kPoints(benchmark::State& state) {
  std::string text = "{\"path\": {\"type\": \"polyline\", \"points\": [";
  for (int i = 0; i < 10000; ++i) text += (i ? "," : "") + std::string("[") + std::to_string(i) + ", 1.5]";
  text += "]}}";
  for (auto _ : state) {
    auto doc = cl::JsonDoc::parse(text, "bench.json");
    benchmark::DoNotOptimize(doc);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_JsonDocParse_10kPoints);

// trace.csv numbers (issue 11 item 4): io::appendNumber against the exact
// std::to_chars with precision 10 it must equal, on trace-like values (positions
// in mm, errors in µm range, efforts), 1,000 numbers per iteration.
namespace {
std::vector<double> traceLikeValues() {
  std::vector<double> v;
  v.reserve(1000);
  double x = 0.37;
  for (int i = 0; i < 1000; ++i) {
    x = std::fmod(x * 3.9 + 0.123, 1.0);
    const double scale = (i % 3 == 0) ? 10.0 : (i % 3 == 1) ? 1e-3 : 1.0;
    v.push_back((i % 2 ? -x : x) * scale);
  }
  return v;
}
}  // namespace

static void BM_NumberAppend_1000(benchmark::State& state) {
  const auto vals = traceLikeValues();
  std::string out;
  out.reserve(40000);
  for (auto _ : state) {
    out.clear();
    for (double d : vals) cl::io::appendNumber(out, d);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_NumberAppend_1000);

static void BM_NumberToChars10_1000(benchmark::State& state) {
  const auto vals = traceLikeValues();
  std::string out;
  out.reserve(40000);
  char buf[64];
  for (auto _ : state) {
    out.clear();
    for (double d : vals) out.append(buf, std::to_chars(buf, buf + sizeof buf, d, std::chars_format::general, 10).ptr);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_NumberToChars10_1000);
