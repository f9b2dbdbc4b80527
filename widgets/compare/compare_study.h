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

// What a request will run: (controller index, estimator) pairs in the study's
// row order (controllers in the order given, then estimators), and what is left
// out and why, in words for people. Left out: a controller that needs an
// estimate with no estimator, a 2-D-only estimator on a 3-D path (the scenario
// reader refuses both), and, without a contour controller, every estimator but
// one: nothing uses the estimate, so each would repeat the baseline run -- the
// baseline runs once, as "none" / "none".
struct ComparePlan {
  std::vector<std::pair<std::size_t, std::string>> runs;
  std::vector<std::string> skipped;
};
ComparePlan planCompare(const std::vector<std::string>& estimators, const std::vector<std::string>& controllers,
                        int pathDim);

// The study of a request: one case per planned run. A controller keeps the base
// scenario's parameters when it is the base's controller, else its defaults; an
// estimator likewise. Throws InputError when the path cannot be built.
study::StudySpec buildCompareStudy(const CompareRequest& r, std::vector<std::string>* skipped = nullptr);

// The name a model has in the dialog's check boxes ("none" for none).
QString estimatorName(const std::string& type);
QString controllerName(const std::string& type);

struct CompareResult {
  study::StudySpec spec;
  std::vector<study::CaseResult> results;  // one per spec.cases
  std::vector<std::string> skipped;
};

// The table of a comparison: estimator, controller (by the names of the check
// boxes), then peak, mean, RMS (µm) and ISE (mm²) of the contour error;
// "unstable" in the number columns for a run that diverged. Numbers in the C
// locale, fixed decimals (util/number_format.h).
ReportTable compareTable(const CompareResult& c);
// The header of that table (also shown while it is empty).
QStringList compareHeader();
// The table as CSV and as Markdown: the same columns and units as on screen
// (µm, not the study files' mm), full precision in the CSV.
std::string compareCsv(const CompareResult& c);
std::string compareMarkdown(const CompareResult& c);
// The PDF report of a comparison: the base scenario, what was compared, the table.
Report compareReport(const CompareResult& c);

}  // namespace cl::gui
