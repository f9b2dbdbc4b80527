// The optimiser: NLopt (BOBYQA, Nelder-Mead, CRS2, ISRES, COBYLA) on the
// evaluations of evaluate.h. Log-scale variables are optimised in log10 space.
// COBYLA and ISRES take the constraints as NLopt inequality constraints; the
// others minimise an exact (L1) penalty of them. Several starts run in parallel,
// each deterministic from the seed, so the result does not depend on the threads.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "tune/evaluate.h"
#include "tune/tune.h"

namespace cl::tune {

struct HistoryRow {
  int start = 0;
  std::vector<double> values;  // natural units
  double objective = 0;        // raw (the penalty when failed)
  std::vector<double> violations;
  bool feasible = true;
  std::string status;  // ok, or the first failing run's status
};

struct TuneResult {
  Evaluation before;            // the set as written
  std::vector<double> start;    // start 0: the first scenario's values, clamped into the bounds
  Evaluation best;              // the chosen evaluation (values in best.values)
  std::vector<HistoryRow> history;  // start by start, in evaluation order
  int evaluations = 0;
  bool feasible = true;         // the best point meets every constraint
  std::vector<std::string> notes;  // NLopt's stop reasons and similar
};

struct TuneOptions {
  const std::atomic<bool>* cancel = nullptr;
  // Evaluations done so far of the budget; called from the optimiser threads.
  std::function<void(int done, int total)> progress;
  // Every evaluation as it is made (the GUI's live objective-vs-evaluation plot);
  // called from the optimiser threads, before `progress`.
  std::function<void(const HistoryRow& row)> evaluated;
  int threads = 0;  // overrides spec.threads when > 0
  // Several processes (MPI, study/ranks.h): one start's evaluations spread their
  // scenarios over the ranks, several starts are shared out among them; every rank
  // returns the same result. Null: this process alone.
  const Ranks* ranks = nullptr;
};

// Runs the whole tune. Throws Cancelled when cancelled; failing runs are penalised
// evaluations (never exceptions).
TuneResult runTune(const TuneSpec& spec, const TuneOptions& opt = {});

// The start values of start 0 (first scenario's values, clamped into the bounds;
// an absent optional parameter starts mid-range).
std::vector<double> startValues(const TuneSpec& spec);

}  // namespace cl::tune
