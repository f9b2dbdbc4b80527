#include "compare/compare_study.h"

#include <cmath>

#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "plots/palette.h"
#include "sim/simulation.h"

namespace cl::gui {

namespace {

ParamValues defaultsOf(const std::vector<const ModelDesc*>& table, const std::string& type) {
  const ModelDesc* d = findModel(table, type);
  return d ? defaultValues(*d) : ParamValues{};
}

}  // namespace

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
  const bool is3D = spec.base.path->dim() == 3;
  for (std::size_t ci = 0; ci < spec.controllers.size(); ++ci) {
    const study::StudyController& ctl = spec.controllers[ci];
    const bool needsEstimate = ctl.config.type != "none" && makeContourController(ctl.config)->needsEstimate();
    for (const std::string& est : spec.estimators) {
      const bool flatOnly = est != "none" && is3D &&
                            !makeEstimator(ModelConfig{est, defaultsOf(estimatorDescs(), est)})->supports3D();
      if ((needsEstimate && est == "none") || flatOnly) {
        if (skipped)
          skipped->push_back(ctl.label + " with " + est +
                             (flatOnly ? ": the estimator is 2-D only and the path is 3-D"
                                       : ": the controller needs an estimate"));
        continue;
      }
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
  }
  return spec;
}

ReportTable compareTable(const CompareResult& c) {
  ReportTable t;
  t.caption = "Contour error of each run (estimator in the loop × contour controller).";
  t.header = {"Estimator", "Contour controller", "Peak [µm]", "Mean [µm]", "RMS [µm]", "ISE [mm²]"};
  t.labelColumns = 2;
  const double scale[4] = {1000, 1000, 1000, 1};
  for (std::size_t i = 0; i < c.spec.cases.size() && i < c.results.size(); ++i) {
    const study::StudyCase& k = c.spec.cases[i];
    QStringList row{modelLabel(k.estimator), modelLabel(c.spec.controllers[k.controller].config.type)};
    for (std::size_t m = 0; m < 4; ++m) {
      const double v = m < c.results[i].values.size() ? c.results[i].values[m] : NAN;
      row << (c.results[i].unstable ? QString("unstable")
                                    : std::isfinite(v) ? QString::number(v * scale[m], 'g', 5) : QString("n/a"));
    }
    t.rows.push_back(row);
  }
  return t;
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
