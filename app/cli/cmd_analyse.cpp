// contourlab-cli analyse CAPTURE.json --out DIR [--spline] [--quiet]
// A recorded run analysed like a simulated one (SPEC section 10, docs/captures.md).
#include <fstream>
#include <iostream>

#include "capture/analyse.h"
#include "commands.h"
#include "io/results_io.h"
#include "util/error.h"

namespace cl::cli {

int cmdAnalyse(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--out", true}, {"--quiet", false}, {"--no-trace", false}, {"--spline", false}});
  if (pa.positional.size() != 1)
    return fail("usage: contourlab-cli analyse CAPTURE.json --out DIR [--spline] [--quiet] [--no-trace]");
  if (!pa.has("--out")) return fail("analyse: --out DIR is required");
  capture::LoadedCapture c = capture::readCaptureFile(pa.positional[0]);
  capture::AnalyseOptions opt;
  opt.spline = pa.has("--spline");
  if (opt.spline && c.curve) return fail("analyse: --spline is for captures without \"path\"");
  capture::Analysis an = capture::analyseCapture(c, opt);
  Json metrics = capture::analysisMetricsJson(an, c);
  writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
    std::ofstream mj(dir / "metrics.json");
    mj << metrics.dump(2) << "\n";
    if (!mj) throw InputError({pa.value("--out"), 0, 0}, "cannot write metrics.json");
    if (!pa.has("--no-trace")) {
      std::ofstream tc(dir / "trace.csv");
      io::writeTraceCsv(tc, an.result.trace);
      if (!tc) throw InputError({pa.value("--out"), 0, 0}, "cannot write trace.csv");
    }
  });
  for (const auto& w : c.data.warnings) {
    std::string s = "warning: " + w.loc.file;
    if (w.loc.line > 0) s += ":" + std::to_string(w.loc.line) + ":" + std::to_string(w.loc.col);
    std::cerr << s << ": " << w.message << "\n";
  }
  if (!pa.has("--quiet")) io::printSummary(std::cout, an.scenario, metrics);
  return 0;
}

int cmdIdentify(const Args& args);  // cmd_identify.cpp
int cmdExport(const Args& args);    // cmd_export.cpp

int cmdCapture(const std::string& cmd, const Args& args) {
  if (cmd == "analyse") return cmdAnalyse(args);
  if (cmd == "identify") return cmdIdentify(args);
  return cmdExport(args);
}

}  // namespace cl::cli
