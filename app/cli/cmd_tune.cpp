// contourlab-cli tune TUNE.json --out DIR [--threads N] [--quiet]
// The optimiser on the contour error of a tuning set (core/tune, docs/tuning.md):
// writes DIR/tuned.json, DIR/result.json and DIR/history.csv.
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "commands.h"
#include "sim/run_budget.h"
#include "tune/optimise.h"
#include "tune/tune.h"
#include "tune/tune_report.h"
#include "util/error.h"

namespace cl::cli {

namespace {

// Where to point when no point met the constraints: the most violated one.
InputError infeasibleError(const tune::TuneSpec& spec, const tune::TuneResult& r, const std::string& out) {
  const auto names = spec.constraints.names();
  std::size_t worst = 0;
  for (std::size_t i = 1; i < names.size() && i < r.best.violations.size(); ++i)
    if (r.best.violations[i] > r.best.violations[worst]) worst = i;
  const auto& c = spec.constraints;
  SourceLoc loc{spec.file, 1, 1};
  if (!names.empty()) {
    const std::string& n = names[worst];
    loc = n == "phase_margin_deg" ? c.phaseLoc : n == "gain_margin_db" ? c.gainLoc
        : n == "effort_peak"      ? c.effortLoc : c.matchLoc;
  }
  std::string msg = r.best.failed ? "every evaluated point failed to run (unstable or refused)"
                                  : "constraints." + (names.empty() ? std::string("?") : names[worst]) +
                                        ": no evaluated point meets the constraints (least-infeasible point: "
                                        "relative violation " +
                                        sim::roughNumber(r.best.totalViolation(), 3) + ")";
  (void)out;
  return InputError(loc, msg + "; result.json and tuned.json hold the least-infeasible point (feasible: false)");
}

}  // namespace

int cmdTune(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--out", true}, {"--threads", true}, {"--quiet", false}});
  if (pa.positional.size() != 1) return fail("usage: contourlab-cli tune TUNE.json --out DIR [--threads N] [--quiet]");
  if (!pa.has("--out")) return fail("tune: --out DIR is required");
  checkOutputFolder(pa.value("--out"));
  tune::TuneOptions opt;
  if (pa.has("--threads")) {
    const std::string t = pa.value("--threads");
    char* end = nullptr;
    const long n = std::strtol(t.c_str(), &end, 10);
    if (t.empty() || *end || n < 1 || n > 1024) return fail("tune: --threads needs a number from 1 to 1024");
    opt.threads = static_cast<int>(n);
  }
  opt.ranks = &cliRanks();
  const tune::TuneSpec spec = tune::readTuneFile(pa.positional[0]);
  const tune::TuneResult r = tune::runTune(spec, opt);
  const std::string result = tune::resultJson(spec, r).dump(2) + "\n";
  const std::string history = tune::historyCsv(spec, r);
  const std::string tuned = tune::tunedScenarioText(spec, r);
  // Under mpirun every rank holds the same result; rank 0 writes it.
  if (cliRanks().rank() == 0) writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
    std::ofstream a(dir / "result.json"), b(dir / "history.csv"), c(dir / "tuned.json");
    a << result;
    b << history;
    c << tuned;
    if (!a || !b || !c) throw InputError({pa.value("--out"), 0, 0}, "cannot write the tune results");
  });
  if (!pa.has("--quiet")) std::cout << tune::summaryText(spec, r);
  if (!r.feasible) throw infeasibleError(spec, r, pa.value("--out"));
  return 0;
}

}  // namespace cl::cli
