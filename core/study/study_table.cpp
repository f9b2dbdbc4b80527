// The study's metrics table as CSV (every column, 10 significant digits) and as
// Markdown (columns that vary, 4 digits, the paper's numbers and ours/paper).
#include <cmath>
#include <cstdio>
#include <set>

#include "study/study.h"
#include "util/format.h"

namespace cl::study {

std::string caseController(const StudySpec& spec, const StudyCase& c) { return spec.controllers[c.controller].label; }

namespace {

std::string num(double v, int digits) { return formatSignificant(v, digits); }

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

// The paper's number for metric m of case c, if an entry gives one.
bool paperValue(const StudySpec& spec, const StudyCase& c, const std::string& metric, double& out) {
  for (const auto& e : spec.paper) {
    if (!e.path.empty() && e.path != spec.paths[c.path].label) continue;
    if (!e.estimator.empty() && e.estimator != c.estimator) continue;
    if (!e.controller.empty() && e.controller != caseController(spec, c)) continue;
    if (e.hasValue && (!c.swept || std::fabs(e.value - c.value) > 1e-12 * (1 + std::fabs(e.value)))) continue;
    for (const auto& [k, v] : e.values)
      if (k == metric) {
        out = v;
        return true;
      }
  }
  return false;
}

bool metricHasPaper(const StudySpec& spec, const std::string& metric) {
  for (const auto& e : spec.paper)
    for (const auto& kv : e.values)
      if (kv.first == metric) return true;
  return false;
}

struct Labels {
  std::string path, estimator, controller, value;
};

Labels labels(const StudySpec& spec, const StudyCase& c) {
  return {spec.paths[c.path].label, c.estimator, caseController(spec, c),
          c.swept ? num(c.value, 10) : std::string("-")};
}

}  // namespace

std::string studyCsv(const StudySpec& spec, const std::vector<CaseResult>& results) {
  std::string out = "path,estimator,controller";
  if (!spec.sweepKey.empty()) out += "," + csvField(spec.sweepKey);
  for (const auto& m : spec.metrics) {
    out += "," + csvField(m.key);
    if (metricHasPaper(spec, m.key)) out += "," + csvField("paper:" + m.key);
  }
  out += ",status\n";
  for (std::size_t i = 0; i < spec.cases.size(); ++i) {
    const StudyCase& c = spec.cases[i];
    const CaseResult& r = results[i];
    Labels l = labels(spec, c);
    out += csvField(l.path) + "," + csvField(l.estimator) + "," + csvField(l.controller);
    if (!spec.sweepKey.empty()) out += "," + (c.swept ? l.value : std::string());
    for (std::size_t m = 0; m < spec.metrics.size(); ++m) {
      out += "," + num(r.values[m], 10);
      if (metricHasPaper(spec, spec.metrics[m].key)) {
        double pv = 0;
        out += "," + (paperValue(spec, c, spec.metrics[m].key, pv) ? num(pv, 10) : std::string());
      }
    }
    out += r.unstable ? ",unstable\n" : ",ok\n";
  }
  return out;
}

std::string studyMarkdown(const StudySpec& spec, const std::vector<CaseResult>& results) {
  std::string out = "# " + spec.name + "\n\n";
  if (!spec.description.empty()) out += spec.description + "\n\n";
  if (!spec.source.empty()) out += "Paper: " + spec.source + (spec.note.empty() ? "" : ". " + spec.note) + "\n\n";

  // Label columns that take more than one value; the constant ones go above the table.
  std::set<std::string> paths, ests, ctls, vals;
  for (const auto& c : spec.cases) {
    Labels l = labels(spec, c);
    paths.insert(l.path);
    ests.insert(l.estimator);
    ctls.insert(l.controller);
    vals.insert(l.value);
  }
  const bool showPath = paths.size() > 1, showEst = ests.size() > 1, showCtl = ctls.size() > 1;
  const bool showVal = !spec.sweepKey.empty();
  std::string fixed;
  auto addFixed = [&](const char* what, const std::set<std::string>& s, bool shown) {
    if (shown || s.empty()) return;
    fixed += (fixed.empty() ? "" : ", ") + std::string(what) + " " + *s.begin();
  };
  addFixed("path", paths, showPath);
  addFixed("estimator", ests, showEst);
  addFixed("controller", ctls, showCtl);
  if (!fixed.empty()) out += "All rows: " + fixed + ".\n\n";

  std::string head = "|", rule = "|";
  auto col = [&](const std::string& name, bool numeric) {
    head += " " + name + " |";
    rule += numeric ? "---:|" : "---|";
  };
  if (showPath) col("path", false);
  if (showEst) col("estimator", false);
  if (showCtl) col("controller", false);
  if (showVal) col(spec.sweepKey, true);
  for (const auto& m : spec.metrics) {
    col(m.label, true);
    if (metricHasPaper(spec, m.key)) {
      col("paper", true);
      col("ours/paper", true);
    }
  }
  out += head + "\n" + rule + "\n";
  for (std::size_t i = 0; i < spec.cases.size(); ++i) {
    const StudyCase& c = spec.cases[i];
    const CaseResult& r = results[i];
    Labels l = labels(spec, c);
    std::string row = "|";
    auto cell = [&](const std::string& s) { row += " " + s + " |"; };
    if (showPath) cell(l.path);
    if (showEst) cell(l.estimator);
    if (showCtl) cell(l.controller);
    if (showVal) cell(l.value);
    for (std::size_t m = 0; m < spec.metrics.size(); ++m) {
      const double v = r.values[m];
      cell(r.unstable ? std::string("unstable") : std::isfinite(v) ? num(v, 4) : std::string("n/a"));
      if (metricHasPaper(spec, spec.metrics[m].key)) {
        double pv = 0;
        const bool has = paperValue(spec, c, spec.metrics[m].key, pv);
        cell(has ? num(pv, 4) : std::string());
        cell(has && pv != 0 && std::isfinite(v) && !r.unstable ? num(v / pv, 3) : std::string());
      }
    }
    out += row + "\n";
  }
  // Which runs diverged, and how.
  std::string notes;
  for (std::size_t i = 0; i < spec.cases.size(); ++i) {
    if (!results[i].unstable) continue;
    Labels l = labels(spec, spec.cases[i]);
    notes += "- " + l.path + ", " + l.estimator + ", " + l.controller +
             (spec.cases[i].swept ? ", " + spec.sweepKey + " " + l.value : std::string()) + ": " +
             results[i].message + "\n";
  }
  if (!notes.empty()) out += "\nRuns that diverged:\n\n" + notes;
  return out;
}

}  // namespace cl::study
