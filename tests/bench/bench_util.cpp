// Scenario-file handling: parsing with position indexing.
#include <benchmark/benchmark.h>

#include <string>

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
