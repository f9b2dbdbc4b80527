// contourlab-bench entry point: the same allocator settings as the CLI and the
// GUI (util/memory.h), so the figures are those a user sees when re-running.
// Set CONTOURLAB_BENCH_DEFAULT_MALLOC=1 to measure with glibc's defaults.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "util/memory.h"

int main(int argc, char** argv) {
  if (std::getenv("CONTOURLAB_BENCH_DEFAULT_MALLOC") == nullptr) cl::util::keepFreedMemoryForReuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
