// contourlab-cli bode SCENARIO.json --out DIR [--points N] [--f-min-hz F] [--quiet]
// The exact discrete loop of every axis (core/frequency/loop.h): DIR/frequency.json
// (margins, crossover, bandwidth, K_v and more keys) and DIR/bode.csv (SPEC section 10,
// docs/tuning.md "Frequency analysis"). Prints a table of the margins.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "commands.h"
#include "frequency/loop.h"
#include "io/scenario_io.h"
#include "util/error.h"

namespace cl::cli {

namespace {

std::string fmt(double v, const char* f) {
  if (!std::isfinite(v)) return "inf";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

double numberArg(const ParsedArgs& pa, const std::string& opt, double fallback, double lo, double hi) {
  if (!pa.has(opt)) return fallback;
  const std::string t = pa.value(opt);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi)
    throw argError(opt, "'" + t + "' is not a number in [" + fmt(lo, "%g") + ", " + fmt(hi, "%g") + "]");
  return v;
}


}  // namespace

int cmdBode(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--out", true}, {"--points", true}, {"--f-min-hz", true}, {"--quiet", false}});
  if (pa.positional.size() != 1)
    return fail("usage: contourlab-cli bode SCENARIO.json --out DIR [--points N] [--f-min-hz F] [--quiet]");
  if (!pa.has("--out")) return fail("bode: --out DIR is required");
  checkOutputFolder(pa.value("--out"));
  const int points = static_cast<int>(numberArg(pa, "--points", 400, 2, 100000));
  if (pa.has("--points") && std::floor(numberArg(pa, "--points", 400, 2, 100000)) != points)
    throw argError("--points", "'" + pa.value("--points") + "' is not a whole number");
  auto doc = JsonDoc::load(pa.positional[0]);
  io::LoadedScenario ls = io::readScenario(*doc);
  const JsonNode axes = doc->root().at("axes");
  const freq::FrequencyReport r = freq::analyseScenario(ls.scenario, &axes);
  const double nyq = 0.5 / ls.scenario.T();
  const double fMin = numberArg(pa, "--f-min-hz", 0.1, 1e-9, nyq);
  if (!(fMin < nyq)) throw argError("--f-min-hz", "must be below the Nyquist frequency " + fmt(nyq, "%g") + " Hz");
  const std::vector<double> grid = freq::logGridHz(fMin, nyq, points);
  const Json j = freq::frequencyJson(r);
  writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
    std::ofstream f(dir / "frequency.json");
    f << j.dump(2) << "\n";
    if (!f) throw InputError({pa.value("--out"), 0, 0}, "cannot write frequency.json");
    std::ofstream c(dir / "bode.csv");
    c << freq::bodeCsv(r, grid);
    if (!c) throw InputError({pa.value("--out"), 0, 0}, "cannot write bode.csv");
  });
  if (!pa.has("--quiet")) {
    std::cout << "axis  PM deg   GM dB   crossover Hz  bandwidth Hz  Kv 1/s    following mm  stable\n";
    for (std::size_t i = 0; i < r.axes.size(); ++i) {
      const auto& a = r.axes[i];
      char line[200];
      std::snprintf(line, sizeof line, "%-5s %-8s %-7s %-13s %-13s %-9s %-13s %s\n", r.loops[i].axis.c_str(),
                    fmt(a.m.phase_margin_deg, "%.2f").c_str(), fmt(a.m.gain_margin_db, "%.2f").c_str(),
                    fmt(a.m.crossover_hz, "%.3f").c_str(), fmt(a.m.bandwidth_hz, "%.3f").c_str(),
                    fmt(a.m.kv_per_s, "%.3f").c_str(), fmt(a.following_error_mm, "%.4f").c_str(),
                    a.m.stable ? "yes" : "NO");
      std::cout << line;
    }
    if (r.axes.size() >= 2) {
      std::cout << "K_v mismatch x-y: " << fmt(100.0 * r.kv_mismatch, "%.2f") << " %; 45-degree line contour error "
                << fmt(1000.0 * r.line45_contour_error_mm, "%.2f") << " um (seed 001 eq 1)\n";
      if (r.circle_radius_mm > 0)
        std::cout << "circle R " << fmt(r.circle_radius_mm, "%g") << " mm: radii " << fmt(r.circle_r_min_mm, "%.5f")
                  << " .. " << fmt(r.circle_r_max_mm, "%.5f") << " mm, mean radius change "
                  << fmt(-1000.0 * r.circle_radius_reduction_mm, "%+.2f") << " um\n";
    }
    for (std::size_t i = 0; i < r.axes.size(); ++i)
      if (!r.axes[i].m.notes.empty()) std::cout << r.loops[i].axis << ": " << r.axes[i].m.notes << "\n";
  }
  return 0;
}

}  // namespace cl::cli
