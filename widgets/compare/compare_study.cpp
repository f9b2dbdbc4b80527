#include "compare/compare_study.h"

#include <cmath>

#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "sim/simulation.h"
#include "util/number_format.h"

namespace cl::gui {

namespace {

ParamValues defaultsOf(const std::vector<const ModelDesc*>& table, const std::string& type) {
  const ModelDesc* d = findModel(table, type);
  return d ? defaultValues(*d) : ParamValues{};
}

}  // namespace

QString estimatorName(const std::string& type) {
  if (type == "none") return "none";
  const ModelDesc* d = findModel(estimatorDescs(), type);
  return QString::fromStdString(d && !d->label.empty() ? d->label : type);
}

QString controllerName(const std::string& type) {
  if (type == "none") return "none";
  const ModelDesc* d = findModel(contourControllerDescs(), type);
  return QString::fromStdString(d && !d->label.empty() ? d->label : type);
}

ComparePlan planCompare(const std::vector<std::string>& estimators, const std::vector<std::string>& controllers,
                        int pathDim) {
  ComparePlan plan;
  auto name = [](const QString& q) { return q.toStdString(); };
  for (std::size_t ci = 0; ci < controllers.size(); ++ci) {
    const std::string& type = controllers[ci];
    if (type == "none") {
      // Nothing uses an estimate: one baseline run stands for every estimator.
      plan.runs.push_back({ci, "none"});
      for (const std::string& est : estimators)
        if (est != "none")
          plan.skipped.push_back(name(estimatorName(est)) +
                                 " without a contour controller: the same run as the baseline (none / none), "
                                 "as nothing uses the estimate");
      continue;
    }
    const ModelDesc* d = findModel(contourControllerDescs(), type);
    const bool needsEstimate = d && makeContourController(ModelConfig{type, defaultValues(*d)})->needsEstimate();
    for (const std::string& est : estimators) {
      const bool flatOnly = est != "none" && pathDim == 3 &&
                            !makeEstimator(ModelConfig{est, defaultsOf(estimatorDescs(), est)})->supports3D();
      if (needsEstimate && est == "none") {
        plan.skipped.push_back(name(controllerName(type)) + " with no estimator: the controller needs an estimate");
        continue;
      }
      if (flatOnly) {
        plan.skipped.push_back(name(controllerName(type)) + " with " + name(estimatorName(est)) +
                               ": the estimator is 2-D only and the path is 3-D");
        continue;
      }
      plan.runs.push_back({ci, est});
    }
  }
  return plan;
}

study::StudySpec buildCompareStudy(const CompareRequest& r, std::vector<std::string>* skipped) {
  study::StudySpec spec;
  const Scenario& b = r.base;
  spec.name = "Comparison: " + b.name;
  spec.description = b.description;
  spec.base.scenario = b;
  spec.base.path = r.path ? r.path : buildScenarioPath(b);
  spec.paths.push_back({"base", spec.base.path, b.path, 0.0});
  spec.estimators = r.estimators;
  for (const std::string& type : r.controllers) {
    study::StudyController c;
    c.label = type;
    c.config = type == b.contourController.type ? b.contourController
                                                 : ModelConfig{type, defaultsOf(contourControllerDescs(), type)};
    spec.controllers.push_back(std::move(c));
  }
  // The study's default columns (docs/studies.md).
  spec.metrics = {{"contour_error.peak_mm", "peak (mm)"},
                  {"contour_error.mean_mm", "mean (mm)"},
                  {"contour_error.rms_mm", "RMS (mm)"},
                  {"contour_error.ise_mm2", "ISE (mm^2)"}};
  const ComparePlan plan = planCompare(r.estimators, r.controllers, spec.base.path->dim());
  if (skipped) *skipped = plan.skipped;
  for (const auto& [ci, est] : plan.runs) {
    const study::StudyController& ctl = spec.controllers[ci];
    study::StudyCase c;
    c.controller = ci;
    c.estimator = est;
    Scenario s = b;
    s.estimator = est;
    if (est != b.estimator) s.estimatorParams = defaultsOf(estimatorDescs(), est);
    s.contourController = ctl.config;
    s.name = b.name + " [" + est + ", " + ctl.label + "]";
    c.scenario = std::move(s);
    spec.cases.push_back(std::move(c));
  }
  return spec;
}

QStringList compareHeader() {
  return {"Estimator", "Contour controller", "Peak [µm]", "Mean [µm]", "RMS [µm]", "ISE [mm²]"};
}

namespace {

// Peak, mean, RMS in µm (the table's unit for the contour error), ISE in mm².
constexpr double kScale[4] = {1000, 1000, 1000, 1};

QString cell(const study::CaseResult& r, std::size_t m, int digits) {
  if (r.unstable) return "unstable";
  const double v = m < r.values.size() ? r.values[m] : NAN;
  return std::isfinite(v) ? formatNumber(v * kScale[m], digits) : QString("n/a");
}

}  // namespace

ReportTable compareTable(const CompareResult& c) {
  ReportTable t;
  t.caption = "Contour error of each run (estimator in the loop × contour controller).";
  t.header = compareHeader();
  t.labelColumns = 2;
  for (std::size_t i = 0; i < c.spec.cases.size() && i < c.results.size(); ++i) {
    const study::StudyCase& k = c.spec.cases[i];
    QStringList row{estimatorName(k.estimator), controllerName(c.spec.controllers[k.controller].config.type)};
    for (std::size_t m = 0; m < 4; ++m) row << cell(c.results[i], m, 5);
    t.rows.push_back(row);
  }
  return t;
}

std::string compareCsv(const CompareResult& c) {
  auto quote = [](const QString& s) {
    return s.contains(',') || s.contains('"') ? "\"" + QString(s).replace("\"", "\"\"") + "\"" : s;
  };
  QStringList lines;
  QStringList h;
  for (const QString& x : compareHeader()) h << quote(x);
  lines << h.join(',');
  for (std::size_t i = 0; i < c.spec.cases.size() && i < c.results.size(); ++i) {
    const study::StudyCase& k = c.spec.cases[i];
    QStringList row{quote(estimatorName(k.estimator)), quote(controllerName(c.spec.controllers[k.controller].config.type))};
    for (std::size_t m = 0; m < 4; ++m) row << cell(c.results[i], m, 10);
    lines << row.join(',');
  }
  return (lines.join('\n') + '\n').toStdString();
}

std::string compareMarkdown(const CompareResult& c) {
  const ReportTable t = compareTable(c);
  auto esc = [](QString s) { return s.replace('|', "\\|"); };
  QString md = "# " + QString::fromStdString(c.spec.name) + "\n\n" + t.caption + "\n\n| ";
  QStringList h;
  for (const QString& x : t.header) h << esc(x);
  md += h.join(" | ") + " |\n|";
  for (int i = 0; i < t.header.size(); ++i) md += i < t.labelColumns ? " --- |" : " ---: |";
  md += "\n";
  for (const QStringList& r : t.rows) {
    QStringList cells;
    for (const QString& x : r) cells << esc(x);
    md += "| " + cells.join(" | ") + " |\n";
  }
  if (!c.skipped.empty()) {
    md += "\nNot run:\n\n";
    for (const std::string& s : c.skipped) md += "- " + esc(QString::fromStdString(s)) + ".\n";
  }
  return md.toStdString();
}

Report compareReport(const CompareResult& c) {
  Report r;
  r.title = QString::fromStdString(c.spec.name);
  const Scenario& b = c.spec.base.scenario;
  if (!b.description.empty()) r.paragraphs << QString::fromStdString(b.description);
  r.paragraphs << QString("Each row is one run of the scenario with that estimator in the loop of that contour "
                          "controller (its parameters from the scenario when it is the scenario's own, else its "
                          "defaults); T = %1 ms, %2 pass(es) over the path.")
                      .arg(b.T() * 1000.0, 0, 'g', 4)
                      .arg(b.iterations());
  for (std::size_t i = 0; i < c.results.size(); ++i)
    if (c.results[i].unstable)
      r.paragraphs << QString::fromStdString("Unstable: " + c.spec.cases[i].scenario.name + ": " + c.results[i].message);
  for (const std::string& s : c.skipped) r.paragraphs << QString::fromStdString("Not run: " + s + ".");
  r.tables.push_back(compareTable(c));
  return r;
}

}  // namespace cl::gui
