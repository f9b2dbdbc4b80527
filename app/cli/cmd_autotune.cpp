// contourlab-cli autotune SCENARIO.json --axis A [--rule zn|tl|no_overshoot]
//                        [--relay U] [--hysteresis MM] [--max-time S] --out DIR [--quiet]
// Relay autotune of one axis (core/frequency/autotune.h, LinuxCNC at_pid style):
// DIR/autotune.json {"ku", "tu_s", "rule", "kp", "ki", "kd", ...} (SPEC section 10,
// docs/tuning.md "Relay autotune").
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "commands.h"
#include "frequency/autotune.h"
#include "io/scenario_io.h"
#include "util/error.h"

namespace cl::cli {

namespace {

double numberOpt(const ParsedArgs& pa, const std::string& opt, double fallback) {
  if (!pa.has(opt)) return fallback;
  const std::string t = pa.value(opt);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0' || !std::isfinite(v)) throw argError(opt, "'" + t + "' is not a number");
  return v;
}

}  // namespace

int cmdAutotune(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--out", true},
                                   {"--axis", true},
                                   {"--rule", true},
                                   {"--relay", true},
                                   {"--hysteresis", true},
                                   {"--max-time", true},
                                   {"--quiet", false}});
  const char* use =
      "usage: contourlab-cli autotune SCENARIO.json --axis A [--rule zn|tl|no_overshoot] [--relay U] "
      "[--hysteresis MM] [--max-time S] --out DIR [--quiet]";
  if (pa.positional.size() != 1) return fail(use);
  if (!pa.has("--out")) return fail("autotune: --out DIR is required");
  if (!pa.has("--axis")) return fail("autotune: --axis A is required (x, y or z)");
  checkOutputFolder(pa.value("--out"));
  freq::RelaySettings set;
  // Without --relay the amplitude is sized from the axis (RelaySettings::autoRelay).
  set.autoRelay = !pa.has("--relay");
  set.relay = numberOpt(pa, "--relay", set.relay);
  if (!(set.relay > 0)) throw argError("--relay", "the relay amplitude must be > 0 (got " + pa.value("--relay") + ")");
  set.hysteresis = numberOpt(pa, "--hysteresis", set.hysteresis);
  if (set.hysteresis < 0) throw argError("--hysteresis", "must be >= 0 mm (got " + pa.value("--hysteresis") + ")");
  set.maxTime = numberOpt(pa, "--max-time", set.maxTime);
  if (!(set.maxTime > 0) || set.maxTime > 1e5) throw argError("--max-time", "must be in (0, 1e5] s");
  set.rule = pa.value("--rule", "zn");
  if (!freq::knownRule(set.rule))
    throw argError("--rule", "unknown rule '" + set.rule + "': expected zn, tl or no_overshoot");
  const std::string axis = pa.value("--axis");
  auto doc = JsonDoc::load(pa.positional[0]);
  io::LoadedScenario ls = io::readScenario(*doc);
  const JsonNode axes = doc->root().at("axes");
  if (!axes.has(axis)) {
    std::string names;
    for (const auto& a : ls.scenario.axes) names += (names.empty() ? "" : ", ") + a.name;
    throw argError("--axis", "unknown axis '" + axis + "': the scenario has " + names);
  }
  // Errors of the run itself (no oscillation within the budget) point at the axis.
  const freq::RelayResult r = freq::relayAutotune(ls.scenario, axis, set, axes.at(axis).keyLoc());
  const Json j = freq::autotuneJson(r);
  writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
    std::ofstream f(dir / "autotune.json");
    f << j.dump(2) << "\n";
    if (!f) throw InputError({pa.value("--out"), 0, 0}, "cannot write autotune.json");
  });
  if (!pa.has("--quiet")) {
    char b[400];
    std::snprintf(b, sizeof b,
                  "axis %s: relay %g, hysteresis %g mm -> amplitude %.6g mm (fundamental %.6g mm), T_u %.6g s, "
                  "K_u %.6g\n",
                  r.axis.c_str(), r.relay, r.hysteresis, r.amplitude, r.fundamental, r.tu, r.ku);
    std::cout << b;
    if (!r.relayNote.empty()) std::cout << r.relayNote << "\n";
    if (r.predictedKu > 0) {
      std::snprintf(b, sizeof b, "linear prediction (exact discrete loop): K_u %.6g, T_u %.6g s\n", r.predictedKu,
                    r.predictedTu);
      std::cout << b;
    }
    std::snprintf(b, sizeof b, "rule %s: kp %.6g, ki %.6g, kd %.6g\n", r.rule.c_str(), r.kp, r.ki, r.kd);
    std::cout << b;
    if (r.hasTunedMargins) {
      std::snprintf(b, sizeof b, "tuned loop: phase margin %.2f deg, gain margin %.2f dB, %s\n", r.tunedPhaseMarginDeg,
                    r.tunedGainMarginDb, r.tunedStable ? "stable" : "UNSTABLE");
      std::cout << b;
    }
  }
  return 0;
}

}  // namespace cl::cli
