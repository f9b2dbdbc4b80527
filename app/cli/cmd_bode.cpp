// contourlab-cli bode SCENARIO.json --out DIR [--points N] [--f-min-hz F]
//                    [--measured prbs|chirp [--amplitude U]] [--quiet]
// contourlab-cli bode CAPTURE.json --out DIR [--segment N] [--periodic] [--quiet]
// The exact discrete loop of every axis (core/frequency/loop.h): DIR/frequency.json
// (margins, crossover, bandwidth, K_v and more keys) and DIR/bode.csv (SPEC section 10,
// docs/tuning.md "Frequency analysis"). Prints a table of the margins. --measured also
// measures every axis on the nonlinear simulator (core/frequency/measure.h) and writes
// DIR/measured.csv.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "capture/capture_file.h"
#include "commands.h"
#include "frequency/loop.h"
#include "frequency/measure.h"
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


// One axis measured with a periodic excitation: 4 periods, the first dropped.
freq::LoopResponse measureAxis(const Scenario& s, int a, const std::string& kind, double amp, const SourceLoc& where) {
  const double T = s.T();
  std::vector<double> w;
  std::size_t period = 0;
  if (kind == "prbs") {
    w = freq::prbsExcitation(12, 4, amp);
    period = 4095;
  } else {
    period = 4096;
    w = freq::chirpExcitation(period, 4, T, 1.0 / (period * T), 0.45 / T, amp);
  }
  const freq::AxisRecording rec = freq::runExcitedAxis(s, a, w);
  for (double y : rec.y)
    if (!std::isfinite(y) || std::abs(y) > 1e6)
      throw InputError(where, "axis " + s.axes[static_cast<std::size_t>(a)].name +
                                  " diverges under the excitation: its loop is unstable");
  freq::WelchOptions opt;
  opt.segment = period;
  opt.skip = period;
  return freq::estimateLoop(rec.w, rec.uc, rec.u, T, opt);
}

// bode CAPTURE.json: the response of a recording whose commanded position carries an
// excitation (measure.h estimateRecorded): T commanded -> actual per axis, the plant
// G (indirect, when the drive input was recorded), the coherence.
int bodeCapture(const ParsedArgs& pa, std::shared_ptr<JsonDoc> doc) {
  for (const char* o : {"--points", "--f-min-hz", "--measured", "--amplitude"})
    if (pa.has(o)) throw argError(o, "applies to a scenario; a capture is measured as recorded");
  const capture::LoadedCapture c = capture::readCaptureDoc(std::move(doc));
  const capture::CaptureData& d = c.data;
  const SourceLoc whole{c.fileName, 1, 1};
  const double T = d.nominalT;
  std::size_t segment = 64;
  while (segment * 2 * 4 <= d.size()) segment *= 2;  // four segments at least
  if (pa.has("--segment")) {
    const double v = numberArg(pa, "--segment", 0, 16, 1e8);
    if (std::floor(v) != v) throw argError("--segment", "'" + pa.value("--segment") + "' is not a whole number");
    segment = static_cast<std::size_t>(v);
  }
  if (d.size() < 2 * segment)
    throw InputError(whole, "the recording has " + std::to_string(d.size()) + " samples: too few for two segments of " +
                                std::to_string(segment) + " (give --segment)");
  freq::WelchOptions opt;
  opt.segment = segment;
  opt.overlap = pa.has("--periodic") ? 0 : segment / 2;
  opt.hann = !pa.has("--periodic");
  const char* names = "xyz";
  std::vector<freq::RecordedResponse> resp;
  Json j;
  j["source"] = "capture";
  j["capture"] = c.fileName;
  j["sampling_time_s"] = T;
  j["segment"] = segment;
  j["window"] = opt.hann ? "hann, half overlap" : "rectangular (periodic excitation)";
  for (int a = 0; a < d.naxes; ++a) {
    resp.push_back(freq::estimateRecorded(d.ref[a], d.pos[a], d.hasU ? &d.u[a] : nullptr, T, opt));
    const freq::RecordedResponse& m = resp.back();
    // Bins the commanded motion excites (its power above 1e-6 of the strongest).
    const double pmax = m.power.empty() ? 0.0 : *std::max_element(m.power.begin(), m.power.end());
    std::size_t used = 0;
    double coh = 0, bw = -1;
    for (std::size_t k = 0; k < m.fHz.size(); ++k) {
      if (!(m.power[k] > 1e-6 * pmax)) continue;
      ++used;
      coh += m.coherence[k];
      if (bw < 0 && m.coherence[k] > 0.8 && std::abs(m.T[k]) < std::sqrt(0.5)) bw = m.fHz[k];
    }
    Json& ja = j["axes"][std::string(1, names[a])];
    ja["excited_bins"] = used;
    ja["mean_coherence"] = used ? coh / static_cast<double>(used) : 0.0;
    ja["bandwidth_hz"] = bw > 0 ? Json(bw) : Json(nullptr);
    ja["has_plant"] = d.hasU;
  }
  writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
    std::ofstream f(dir / "frequency.json");
    f << j.dump(2) << "\n";
    if (!f) throw InputError({pa.value("--out"), 0, 0}, "cannot write frequency.json");
    std::ofstream mc(dir / "measured.csv");
    mc.precision(9);
    mc << "f_hz";
    for (int a = 0; a < d.naxes; ++a) {
      const char n = names[a];
      mc << ',' << n << "_T_db," << n << "_T_deg";
      if (d.hasU) mc << ',' << n << "_G_db," << n << "_G_deg";
      mc << ',' << n << "_coherence";
    }
    mc << '\n';
    auto db = [](std::complex<double> h) { return 20.0 * std::log10(std::abs(h)); };
    auto deg = [](std::complex<double> h) { return std::arg(h) * 180.0 / std::numbers::pi; };
    for (std::size_t k = 0; k < resp[0].fHz.size(); ++k) {
      mc << resp[0].fHz[k];
      for (const auto& m : resp) {
        mc << ',' << db(m.T[k]) << ',' << deg(m.T[k]);
        if (!m.G.empty()) mc << ',' << db(m.G[k]) << ',' << deg(m.G[k]);
        mc << ',' << m.coherence[k];
      }
      mc << '\n';
    }
    if (!mc) throw InputError({pa.value("--out"), 0, 0}, "cannot write measured.csv");
  });
  if (!pa.has("--quiet")) {
    std::cout << "capture " << c.name << ": " << d.size() << " samples at " << fmt(T * 1000.0, "%g") << " ms, segments of "
              << segment << (opt.hann ? " (Hann, half overlap)" : " (rectangular)") << "\n";
    for (int a = 0; a < d.naxes; ++a) {
      const Json& ja = j["axes"][std::string(1, names[a])];
      std::cout << names[a] << ": " << ja["excited_bins"].get<std::size_t>() << " excited bins, mean coherence "
                << fmt(ja["mean_coherence"].get<double>(), "%.4f") << ", closed-loop -3 dB at "
                << (ja["bandwidth_hz"].is_null() ? std::string("(not reached where coherent)")
                                                 : fmt(ja["bandwidth_hz"].get<double>(), "%.3f") + " Hz")
                << (d.hasU ? ", plant G from the drive input" : "") << "\n";
    }
    if (j["axes"]["x"]["mean_coherence"].get<double>() < 0.5)
      std::cout << "low coherence: the commanded motion hardly excites the axes; record a chirp or PRBS on the setpoint\n";
  }
  return 0;
}

}  // namespace

int cmdBode(const Args& args) {
  ParsedArgs pa = parseArgs(args, {{"--out", true}, {"--points", true}, {"--f-min-hz", true}, {"--quiet", false},
                                         {"--measured", true}, {"--amplitude", true},
                                         {"--segment", true}, {"--periodic", false}});
  if (pa.positional.size() != 1)
    return fail("usage: contourlab-cli bode SCENARIO.json --out DIR [--points N] [--f-min-hz F] "
                "[--measured prbs|chirp [--amplitude U]] [--quiet]");
  if (!pa.has("--out")) return fail("bode: --out DIR is required");
  checkOutputFolder(pa.value("--out"));
  const int points = static_cast<int>(numberArg(pa, "--points", 400, 2, 100000));
  if (pa.has("--points") && std::floor(numberArg(pa, "--points", 400, 2, 100000)) != points)
    throw argError("--points", "'" + pa.value("--points") + "' is not a whole number");
  auto doc = JsonDoc::load(pa.positional[0]);
  // A capture description (SPEC section 10) is measured as recorded.
  if (doc->root().has("capture")) return bodeCapture(pa, doc);
  if (pa.has("--segment") || pa.has("--periodic"))
    throw argError(pa.has("--segment") ? "--segment" : "--periodic", "applies to a capture (CAPTURE.json)");
  io::LoadedScenario ls = io::readScenario(*doc);
  const JsonNode axes = doc->root().at("axes");
  const freq::FrequencyReport r = freq::analyseScenario(ls.scenario, &axes);
  const double nyq = 0.5 / ls.scenario.T();
  const double fMin = numberArg(pa, "--f-min-hz", 0.1, 1e-9, nyq);
  if (!(fMin < nyq)) throw argError("--f-min-hz", "must be below the Nyquist frequency " + fmt(nyq, "%g") + " Hz");
  const std::vector<double> grid = freq::logGridHz(fMin, nyq, points);
  Json j = freq::frequencyJson(r);
  const std::string measured = pa.value("--measured");
  if (pa.has("--measured") && measured != "prbs" && measured != "chirp")
    throw argError("--measured", "unknown excitation '" + measured + "': expected prbs or chirp");
  if (pa.has("--amplitude") && !pa.has("--measured")) throw argError("--amplitude", "needs --measured");
  const double amp = numberArg(pa, "--amplitude", 1.0, 1e-12, 1e12);
  std::vector<freq::LoopResponse> meas;
  if (pa.has("--measured")) {
    for (int a = 0; a < ls.scenario.naxes(); ++a)
      meas.push_back(measureAxis(ls.scenario, a, measured, amp, axes.at(ls.scenario.axes[static_cast<std::size_t>(a)].name).keyLoc()));
    // How far the measurement is from the linear model, and how linear it was.
    for (std::size_t a = 0; a < meas.size(); ++a) {
      const auto& m = meas[a];
      double worstMag = 0, worstDeg = 0, coh = 0;
      const double pmax = *std::max_element(m.power.begin(), m.power.end());
      std::size_t used = 0;
      for (std::size_t k = 0; k < m.fHz.size(); ++k) {
        if (m.power[k] < 1e-4 * pmax) continue;  // not excited (the chirp's band ends at 0.45 / T)
        ++used;
        const auto e = r.loops[a].open(2 * std::numbers::pi * m.fHz[k]);
        worstMag = std::max(worstMag, std::abs(std::abs(m.L[k]) / std::abs(e) - 1.0));
        worstDeg = std::max(worstDeg, std::abs(std::arg(m.L[k] / e)) * 180.0 / std::numbers::pi);
        coh += m.coherence[k];
      }
      Json& ja = j["axes"][r.loops[a].axis];
      ja["measured_excitation"] = measured;
      ja["measured_amplitude"] = amp;
      ja["measured_max_L_error"] = worstMag;
      ja["measured_max_L_error_deg"] = worstDeg;
      ja["measured_mean_coherence"] = used ? coh / static_cast<double>(used) : 0.0;
    }
  }
  writeOutputsAtomically(pa.value("--out"), [&](const std::filesystem::path& dir) {
    std::ofstream f(dir / "frequency.json");
    f << j.dump(2) << "\n";
    if (!f) throw InputError({pa.value("--out"), 0, 0}, "cannot write frequency.json");
    std::ofstream c(dir / "bode.csv");
    c << freq::bodeCsv(r, grid);
    if (!c) throw InputError({pa.value("--out"), 0, 0}, "cannot write bode.csv");
    if (!meas.empty()) {
      std::ofstream mc(dir / "measured.csv");
      mc.precision(9);
      mc << "f_hz";
      for (const auto& l : r.loops)
        mc << ',' << l.axis << "_L_db," << l.axis << "_L_deg," << l.axis << "_T_db," << l.axis << "_T_deg," << l.axis
           << "_coherence";
      mc << '\n';
      for (std::size_t k = 0; k < meas[0].fHz.size(); ++k) {
        mc << meas[0].fHz[k];
        for (const auto& m : meas)
          mc << ',' << 20.0 * std::log10(std::abs(m.L[k])) << ',' << std::arg(m.L[k]) * 180.0 / std::numbers::pi << ','
             << 20.0 * std::log10(std::abs(m.Tc[k])) << ',' << std::arg(m.Tc[k]) * 180.0 / std::numbers::pi << ','
             << m.coherence[k];
        mc << '\n';
      }
      if (!mc) throw InputError({pa.value("--out"), 0, 0}, "cannot write measured.csv");
    }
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
    for (std::size_t i = 0; i < meas.size(); ++i) {
      const Json& ja = j["axes"][r.loops[i].axis];
      std::cout << r.loops[i].axis << " measured (" << measured << ", amplitude " << fmt(amp, "%g")
                << "): L within " << fmt(100.0 * ja["measured_max_L_error"].get<double>(), "%.3g") << " % and "
                << fmt(ja["measured_max_L_error_deg"].get<double>(), "%.3g") << " deg of the linear model, mean coherence "
                << fmt(ja["measured_mean_coherence"].get<double>(), "%.4f") << "\n";
    }
  }
  return 0;
}

}  // namespace cl::cli
