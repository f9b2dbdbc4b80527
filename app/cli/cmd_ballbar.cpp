// contourlab-cli ballbar SCENARIO.json --out DIR [--quiet]
// Runs the circular test of the scenario (path type circular_test, or a full
// circle for one direction) and writes DIR/ballbar.json (SPEC section 10,
// docs/ballbar.md). The one-page ballbar.pdf needs Qt's PDF writer: the GUI's report
// export makes it; the CLI writes the JSON and prints the diagnosis table.
#include <fstream>
#include <iostream>

#include "ballbar/circular_test.h"
#include "commands.h"
#include "io/scenario_io.h"
#include "util/error.h"

namespace cl::cli {

int cmdBallbar(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--out", true}, {"--quiet", false}});
  if (pa.positional.size() != 1) return fail("usage: contourlab-cli ballbar SCENARIO.json --out DIR [--quiet]");
  if (!pa.has("--out")) return fail("ballbar: --out DIR is required");
  auto doc = JsonDoc::load(pa.positional[0]);
  io::LoadedScenario ls = io::readScenario(*doc);
  const JsonNode pathNode = doc->root().at("path");
  const analysis::CircularTestSpec spec = analysis::circularTestSpec(ls.scenario, &pathNode);
  const analysis::CircularTestResult r = analysis::runCircularTest(ls.scenario, spec);
  const Json j = analysis::ballbarJson(r);
  writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
    std::ofstream f(dir / "ballbar.json");
    f << j.dump(2) << "\n";
    if (!f) throw InputError({pa.value("--out"), 0, 0}, "cannot write ballbar.json");
  });
  if (!pa.has("--quiet")) std::cout << analysis::ballbarSummary(r);
  return 0;
}

}  // namespace cl::cli
