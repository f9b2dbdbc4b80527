// contourlab-cli identify CAPTURE.json --plant type1|second_order|mass_friction --out DIR
//   [--dead-time-samples N] [--max-evaluations N] [--write-best] [--quiet]
// Fits each axis's plant to a capture (SPEC section 10, docs/captures.md). Exit 3
// when the fit does not converge (files only with --write-best).
#include <charconv>
#include <fstream>
#include <iostream>

#include "capture/identify.h"
#include "commands.h"
#include "util/error.h"

namespace cl::cli {

namespace {

int intOption(const ParsedArgs& pa, const std::string& name, int fallback, int lo, int hi) {
  if (!pa.has(name)) return fallback;
  std::string v = pa.value(name);
  int x = 0;
  auto r = std::from_chars(v.data(), v.data() + v.size(), x);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size() || x < lo || x > hi)
    throw InputError({}, "identify: " + name + " takes an integer from " + std::to_string(lo) + " to " +
                             std::to_string(hi) + ", not '" + v + "'");
  return x;
}

}  // namespace

int cmdIdentify(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--out", true},
                                   {"--plant", true},
                                   {"--dead-time-samples", true},
                                   {"--max-evaluations", true},
                                   {"--write-best", false},
                                   {"--quiet", false}});
  if (pa.positional.size() != 1)
    return fail("usage: contourlab-cli identify CAPTURE.json --plant type1|second_order|mass_friction --out DIR "
                "[--dead-time-samples N] [--max-evaluations N] [--write-best] [--quiet]");
  if (!pa.has("--out")) return fail("identify: --out DIR is required");
  if (!pa.has("--plant")) return fail("identify: --plant type1|second_order|mass_friction is required");
  capture::IdentifyOptions opt;
  opt.family = pa.value("--plant");
  if (opt.family != "type1" && opt.family != "second_order" && opt.family != "mass_friction")
    return fail("identify: unknown --plant '" + opt.family + "' (known: type1, second_order, mass_friction)");
  opt.maxDeadTimeSamples = intOption(pa, "--dead-time-samples", 0, 0, 1000);
  opt.maxEvaluations = intOption(pa, "--max-evaluations", opt.maxEvaluations, 1, 1000000);
  capture::LoadedCapture c = capture::readCaptureFile(pa.positional[0]);
  capture::Identification id = capture::identify(c, opt);
  const bool ok = id.converged();
  if (ok || pa.has("--write-best")) {
    Json fit = capture::fitJson(id, opt);
    Json scen = capture::identifiedScenarioJson(c, id);
    writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
      std::ofstream f(dir / "fit.json");
      f << fit.dump(2) << "\n";
      std::ofstream s(dir / "identified.json");
      s << scen.dump(2) << "\n";
      if (!f || !s) throw InputError({pa.value("--out"), 0, 0}, "cannot write fit.json / identified.json");
    });
  }
  if (!pa.has("--quiet") || !ok) std::cout << capture::identifyReport(id);
  if (!ok) {
    std::cerr << "identify: the fit did not converge" << (pa.has("--write-best") ? " (best fit written)" : "")
              << "\n";
    return 3;
  }
  return 0;
}

}  // namespace cl::cli
