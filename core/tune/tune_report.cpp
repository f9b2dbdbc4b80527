#include "tune/tune_report.h"

#include <cmath>
#include <sstream>

#include "io/results_io.h"
#include "sim/run_budget.h"

namespace cl::tune {

namespace {

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json figures(const TuneSpec& spec, const Evaluation& e) {
  Json j = Json::object();
  j["objective"] = number(e.objective);
  j["failed"] = e.failed;
  j["feasible"] = e.feasible;
  j["peak_mm"] = number(e.sum.peak);
  j["mean_mm"] = number(e.sum.mean);
  j["rms_mm"] = number(e.sum.rms);
  j["ise_mm2"] = number(e.sum.ise);
  const auto names = spec.constraints.names();
  if (!names.empty()) {
    Json c = Json::object();
    for (std::size_t i = 0; i < names.size() && i < e.violations.size(); ++i) c[names[i]] = number(e.violations[i]);
    j["violations"] = c;
  }
  Json list = Json::array();
  for (std::size_t k = 0; k < e.scenarios.size(); ++k) {
    const ScenarioOutcome& o = e.scenarios[k];
    Json s = {{"file", spec.scenarios[k].file}, {"status", o.status}};
    if (!o.message.empty()) s["message"] = o.message;
    if (o.status == "ok") {
      s["peak_mm"] = o.contour.peak;
      s["mean_mm"] = o.contour.mean;
      s["rms_mm"] = o.contour.rms;
      s["ise_mm2"] = o.contour.ise;
      Json axes = Json::object();
      for (std::size_t a = 0; a < o.axes.size(); ++a) {
        Json ax = {{"effort_peak", o.effortPeak[a]}};
        if (o.axes[a].hasKv) ax["kv_per_s"] = o.axes[a].kvPerS;
        if (o.axes[a].hasMargins) {
          ax["phase_margin_deg"] = number(o.axes[a].phaseMarginDeg);
          ax["gain_margin_db"] = number(o.axes[a].gainMarginDb);
        }
        axes[o.axes[a].axis] = ax;
      }
      s["axes"] = axes;
    }
    list.push_back(s);
  }
  j["scenarios"] = list;
  return j;
}

}  // namespace

Json resultJson(const TuneSpec& spec, const TuneResult& r) {
  Json j = Json::object();
  Json values = Json::object(), start = Json::object();
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    values[spec.variables[i].key] = r.best.values.empty() ? number(r.start[i]) : number(r.best.values[i]);
    start[spec.variables[i].key] = r.start[i];
  }
  j["values"] = values;
  j["start"] = start;
  j["before"] = figures(spec, r.before);
  j["after"] = figures(spec, r.best);
  j["evaluations"] = r.evaluations;
  j["feasible"] = r.feasible;
  j["objective"] = objectiveName(spec.objective);
  j["algorithm"] = algorithmName(spec.algorithm);
  j["seed"] = spec.seed;
  j["starts"] = spec.starts;
  j["notes"] = r.notes;
  return j;
}

std::string historyCsv(const TuneSpec& spec, const TuneResult& r) {
  std::string out = "eval,start";
  for (const auto& v : spec.variables) out += "," + v.key;
  out += ",objective,feasible";
  for (const auto& n : spec.constraints.names()) out += "," + n;
  out += ",status\n";
  int k = 0;
  for (const HistoryRow& h : r.history) {
    out += std::to_string(++k) + "," + std::to_string(h.start);
    for (double v : h.values) {
      out += ',';
      io::appendNumber(out, v);
    }
    out += ',';
    io::appendNumber(out, h.objective);
    out += h.feasible ? ",1" : ",0";
    for (double v : h.violations) {
      out += ',';
      io::appendNumber(out, v);
    }
    out += "," + h.status + "\n";
  }
  return out;
}

std::string tunedScenarioText(const TuneSpec& spec, const TuneResult& r) {
  Scenario s = spec.scenarios.front().loaded.scenario;
  const std::vector<double>& x = r.best.values.empty() ? r.start : r.best.values;
  for (std::size_t i = 0; i < spec.variables.size(); ++i) setValue(s, spec.variables[i].targets[0], x[i]);
  s.name += " (tuned)";
  return io::writeScenario(s);
}

std::string summaryText(const TuneSpec& spec, const TuneResult& r) {
  std::ostringstream os;
  auto g = [](double v) { return sim::roughNumber(v, 5); };
  os << "tune: " << objectiveName(spec.objective) << " of the contour error over " << spec.scenarios.size()
     << " scenario(s), " << algorithmName(spec.algorithm) << ", " << r.evaluations << " evaluations\n";
  os << "  before: " << (r.before.failed ? std::string("failed") : g(r.before.objective)) << "\n";
  os << "  after:  " << g(r.best.objective) << (r.feasible ? "" : "  (infeasible: no point met the constraints)")
     << "\n";
  const auto& b0 = r.before.scenarios.front().axes;
  const auto& a0 = r.best.scenarios.front().axes;
  for (std::size_t a = 0; a < a0.size() && a < b0.size(); ++a) {
    if (!a0[a].hasMargins || !b0[a].hasMargins) continue;
    os << "  axis " << a0[a].axis << ": phase margin " << g(b0[a].phaseMarginDeg) << " -> " << g(a0[a].phaseMarginDeg)
       << " deg, gain margin " << g(b0[a].gainMarginDb) << " -> " << g(a0[a].gainMarginDb) << " dB, K_v "
       << g(b0[a].kvPerS) << " -> " << g(a0[a].kvPerS) << " 1/s\n";
  }
  for (std::size_t i = 0; i < spec.variables.size(); ++i)
    os << "  " << spec.variables[i].key << " = " << g(r.best.values.empty() ? r.start[i] : r.best.values[i])
       << "  (start " << g(r.start[i]) << ")\n";
  return os.str();
}

}  // namespace cl::tune
