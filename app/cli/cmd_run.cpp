// contourlab-cli run SCENARIO.json --out DIR [--save-weights FILE]
#include <fstream>
#include <iostream>
#include <optional>

#include "commands.h"
#include "control/neuro/neuro_weights.h"
#include "io/results_io.h"
#include "io/scenario_io.h"
#include "sim/simulation.h"
#include "util/error.h"

namespace cl::cli {

int cmdRun(const Args& args) {
  ParsedArgs pa = parseArgs(
      args, {{"--out", true}, {"--quiet", false}, {"--no-trace", false}, {"--save-weights", true}});
  if (pa.positional.size() != 1)
    return fail("usage: contourlab-cli run SCENARIO.json --out DIR [--quiet] [--no-trace] [--save-weights FILE]");
  if (!pa.has("--out")) return fail("run: --out DIR is required");
  checkOutputFolder(pa.value("--out"));  // before the run, not after it
  io::LoadedScenario ls = io::readScenarioFile(pa.positional[0]);
  const bool saveWeights = pa.has("--save-weights");
  if (saveWeights && ls.scenario.contourController.type != "neuro")
    return fail("run: --save-weights needs the neuro contour controller (contour.controller.type \"neuro\")");
  SimOptions opt;
  opt.recordTrace = true;
  // The neuro controller hands its net to the innermost open capture after every pass.
  std::optional<neuro::WeightsCapture> capture;
  if (saveWeights) capture.emplace();
  SimResult r = simulate(ls.scenario, *ls.path, opt);
  Json metrics = io::metricsJson(ls.scenario, r.metrics);
  writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
    std::ofstream mj(dir / "metrics.json");
    mj << metrics.dump(2) << "\n";
    if (!mj) throw InputError({pa.value("--out"), 0, 0}, "cannot write metrics.json");
    if (!pa.has("--no-trace")) {
      std::ofstream tc(dir / "trace.csv");
      io::writeTraceCsv(tc, r.trace);
      if (!tc) throw InputError({pa.value("--out"), 0, 0}, "cannot write trace.csv");
    }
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
