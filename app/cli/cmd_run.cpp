// contourlab-cli run SCENARIO.json --out DIR [--save-weights FILE] [--max-samples N]
#include <fstream>
#include <iostream>
#include <new>
#include <optional>
#include <stdexcept>

#include "commands.h"
#include "control/neuro/neuro_weights.h"
#include "io/results_io.h"
#include "io/scenario_io.h"
#include "sim/run_budget.h"
#include "sim/simulation.h"
#include "util/error.h"

namespace cl::cli {

int cmdRun(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--out", true},
                                   {"--quiet", false},
                                   {"--no-trace", false},
                                   {"--save-weights", true},
                                   {"--max-samples", true}});
  if (pa.positional.size() != 1)
    return fail("usage: contourlab-cli run SCENARIO.json --out DIR [--quiet] [--no-trace] [--save-weights FILE] "
                "[--max-samples N]");
  if (!pa.has("--out")) return fail("run: --out DIR is required");
  checkOutputFolder(pa.value("--out"));  // before the run, not after it
  SimOptions opt;
  if (pa.has("--max-samples")) {
    const auto limit = sim::parseSampleLimit(pa.value("--max-samples"));
    if (!limit) return fail("run: --max-samples needs a number >= 1 (e.g. 1e9)");
    opt.budget.maxSamples = *limit;
  }
  const std::string file = pa.positional[0];
  io::LoadedScenario ls = io::readScenarioFile(file);
  const bool saveWeights = pa.has("--save-weights");
  if (saveWeights && ls.scenario.contourController.type != "neuro")
    return fail("run: --save-weights needs the neuro contour controller (contour.controller.type \"neuro\")");
  const bool writeTrace = !pa.has("--no-trace");
  // trace.csv is written while the run goes (no trace in memory) unless compared
  // models add columns that exist only after the run.
  const bool streamTrace = writeTrace && ls.scenario.compareEstimators.empty();
  opt.recordTrace = writeTrace && !streamTrace;
  // The neuro controller hands its net to the innermost open capture after every pass.
  std::optional<neuro::WeightsCapture> capture;
  if (saveWeights) capture.emplace();
  Json metrics;
  // Everything is written into a fresh folder that replaces --out only when the
  // run has succeeded: a run that fails midway leaves nothing behind.
  writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
    std::optional<std::ofstream> tc;
    std::optional<io::TraceCsvWriter> sink;
    if (streamTrace) {
      tc.emplace(dir / "trace.csv");
      sink.emplace(*tc, ls.scenario.naxes());
      opt.sink = &*sink;
    }
    SimResult r;
    try {
      r = simulate(ls.scenario, *ls.path, opt);
    } catch (const sim::RunBudgetError& e) {
      // Point at the key the budget blames, in the scenario file.
      throw InputError(sim::locateScenarioKey(*JsonDoc::load(file), e.key()), e.message());
    } catch (const std::bad_alloc&) {
      throw InputError({file, 1, 1}, "the run needs more memory than this machine can give (try --no-trace, a "
                                     "shorter path or a larger sampling_time_s)");
    } catch (const std::length_error&) {
      throw InputError({file, 1, 1}, "the run is too large to hold in memory (try --no-trace or a shorter path)");
    }
    if (sink) sink->finish();
    metrics = io::metricsJson(ls.scenario, r.metrics);
    std::ofstream mj(dir / "metrics.json");
    mj << metrics.dump(2) << "\n";
    if (!mj) throw InputError({pa.value("--out"), 0, 0}, "cannot write metrics.json");
    if (writeTrace && !streamTrace) {
      tc.emplace(dir / "trace.csv");
      io::writeTraceCsv(*tc, r.trace);
    }
    if (tc) tc->flush();
    if (tc && !*tc) throw InputError({pa.value("--out"), 0, 0}, "cannot write trace.csv");
    // The trained net of the last pass (docs/neuro.md); if it cannot be written, no output is left.
    if (saveWeights) {
      try {
        neuro::saveWeights(capture->weights(), pa.value("--save-weights"));
      } catch (const InputError& e) {
        throw argError("--save-weights", "'" + pa.value("--save-weights") + "': " + e.message());
      }
    }
  });
  if (!pa.has("--quiet")) io::printSummary(std::cout, ls.scenario, metrics);
  return 0;
}

int cmdDocs(const Args& args) {
  if (args.size() == 1 && args[0] == "scenario") {
    std::cout << io::scenarioReferenceMarkdown();
    return 0;
  }
  return fail("usage: contourlab-cli docs scenario");
}

}  // namespace cl::cli
