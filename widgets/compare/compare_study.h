// Tools > Compare: the current scenario x a set of estimators x a set of contour
// controllers, built in memory as a core study (core/study/study.h) and run by
// the core's study runner, so the numbers are the CLI's `study` numbers.
#pragma once

#include <QString>

#include <memory>
#include <string>
#include <vector>

#include "export/report_pdf.h"
#include "study/study.h"

namespace cl::gui {

struct CompareRequest {
  Scenario base;                             // the current scenario
  std::shared_ptr<const geo::Curve> path;    // its path (null: built from base.path)
  std::vector<std::string> estimators;       // names from estimatorDescs(), or "none"
  std::vector<std::string> controllers;      // types from contourControllerDescs(), or "none"
};

// The study of a request: one case per (controller, estimator), controllers in
// the order given, then estimators (the study's row order). A controller keeps the
// base scenario's parameters when it is the base's controller, else its defaults;
// an estimator likewise. Combinations the scenario reader would refuse (a
// controller that needs an estimate with "none", a 2-D-only estimator on a 3-D
// path) are left out and named in *skipped. Throws InputError when the path
// cannot be built.
study::StudySpec buildCompareStudy(const CompareRequest& r, std::vector<std::string>* skipped = nullptr);

struct CompareResult {
  study::StudySpec spec;
  std::vector<study::CaseResult> results;  // one per spec.cases
  std::vector<std::string> skipped;
};

// The table of a comparison: estimator, controller, then peak, mean, RMS (µm) and
// ISE (mm²) of the contour error; "unstable" in the number columns for a run that
// diverged.
ReportTable compareTable(const CompareResult& c);
// The PDF report of a comparison: the base scenario, what was compared, the table.
Report compareReport(const CompareResult& c);

}  // namespace cl::gui
