// contourlab-cli run SCENARIO.json --out DIR
#include <fstream>
#include <iostream>

#include "commands.h"
#include "io/results_io.h"
#include "io/scenario_io.h"
#include "sim/simulation.h"
#include "util/error.h"

namespace cl::cli {

int cmdRun(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--out", true}, {"--quiet", false}, {"--no-trace", false}});
  if (pa.positional.size() != 1) return fail("usage: contourlab-cli run SCENARIO.json --out DIR [--quiet] [--no-trace]");
  if (!pa.has("--out")) return fail("run: --out DIR is required");
  io::LoadedScenario ls = io::readScenarioFile(pa.positional[0]);
  SimOptions opt;
  opt.recordTrace = true;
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
