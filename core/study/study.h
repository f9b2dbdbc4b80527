// Studies: a matrix of simulation runs on top of a base scenario -- paths x
// estimators x contour controllers x values of one controller parameter -- run on
// all cores, with one row of metrics per run (the papers' tables come out of it).
// STUDY.json is documented in docs/studies.md; every problem in it is an InputError
// with its file, line and column, found before anything runs.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "geometry/curve.h"
#include "io/scenario_io.h"
#include "sim/scenario.h"
#include "study/ranks.h"
#include "util/json_doc.h"

namespace cl::study {

struct StudyPath {
  std::string label;
  std::shared_ptr<const geo::Curve> curve;
  Json path;            // as written (copied into each case's scenario)
  double feed = 0.0;    // > 0: overrides the base feed
};

struct StudyController {
  std::string label;
  ModelConfig config;
  std::string estimator;  // non-empty: this controller runs with this model only
  bool hasEstimatorParams = false;
  ParamValues estimatorParams;  // for `estimator`
};

// A metric column: a dotted path into metrics.json (io::metricAt); "{estimator}"
// in it is replaced by the row's estimator, "{path}" by the path label.
struct StudyMetric {
  std::string key;
  std::string label;
};

// Published numbers for the rows that match (an empty selector matches any row).
struct PaperEntry {
  std::string path, estimator, controller;
  bool hasValue = false;
  double value = 0.0;
  std::vector<std::pair<std::string, double>> values;  // metric key (as in "metrics") -> number
};

struct StudyCase {
  std::size_t path = 0, controller = 0;
  std::string estimator;  // the model in the loop
  bool swept = false;  // the controller has the swept parameter
  double value = 0.0;  // its value in this case
  Scenario scenario;   // the complete scenario of this run
};

struct StudySpec {
  std::string name, description, source, note;
  std::string file;  // the study file as named
  io::LoadedScenario base;
  std::vector<StudyPath> paths;
  std::vector<std::string> estimators;
  // Parameters of a model wherever it runs (top-level "estimator_params").
  std::vector<std::pair<std::string, ParamValues>> estimatorParams;
  std::vector<StudyController> controllers;
  std::string sweepKey;  // empty: no sweep
  std::vector<double> sweepValues;
  std::vector<StudyMetric> metrics;
  std::vector<PaperEntry> paper;
  int threads = 0;  // 0 = one per hardware thread
  std::vector<StudyCase> cases;  // the expanded matrix, in output order
};

StudySpec readStudyFile(const std::string& fileName);
StudySpec readStudy(const JsonDoc& doc);

struct CaseResult {
  bool unstable = false;
  std::string message;          // the UnstableError text when unstable
  std::vector<double> values;   // one per metric; NaN when metrics.json has no such number
};

struct RunOptions {
  int threads = 0;  // overrides spec.threads when > 0
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(std::size_t done, std::size_t total)> progress;  // from worker threads
  double maxSamples = 1e8;  // per run (sim/run_budget.h); a case beyond it stops the study
  // Several processes (MPI): each runs the cases it owns, then all exchange their
  // results, so every rank returns the same table. Null: this process alone.
  const Ranks* ranks = nullptr;
};

// Runs every case (each on its own thread of a pool); results in case order, so
// the output does not depend on the number of threads. A case that diverges is
// reported as unstable, the others still run. Throws Cancelled when cancelled.
std::vector<CaseResult> runStudy(const StudySpec& spec, const RunOptions& opt = {});

// The metrics table: one row per case. CSV with 10 significant digits, Markdown
// with 4 and the paper's numbers and ratios beside ours where given.
std::string studyCsv(const StudySpec& spec, const std::vector<CaseResult>& results);
std::string studyMarkdown(const StudySpec& spec, const std::vector<CaseResult>& results);

// The row labels of a case (also used to match paper entries).
std::string caseController(const StudySpec& spec, const StudyCase& c);
std::string metricKeyFor(const StudySpec& spec, const StudyCase& c, const std::string& key);

}  // namespace cl::study
