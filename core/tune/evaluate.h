// One evaluation of the optimiser: the variables set in every scenario of the
// tuning set (through their resolved ParamTargets), each scenario simulated with
// metrics only, the objective summed over the set and the constraints measured.
// A run that diverges or that the run budget refuses is a penalised evaluation,
// never an exception. Runs are independent, so they go to a pool of threads; the
// sums are taken in scenario order, so the figures do not depend on the threads.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "sim/simulation.h"
#include "study/ranks.h"
#include "tune/loop_figures.h"
#include "tune/tune.h"

namespace cl::tune {

struct ScenarioOutcome {
  std::string status = "ok";  // ok | unstable | budget | error
  std::string message;
  double failTime = 0;  // when an unstable run diverged (s)
  ErrorStats contour;
  double effortPeak[3] = {0, 0, 0};
  std::vector<AxisFigures> axes;  // empty when not computed
};

struct Evaluation {
  std::vector<double> values;  // natural units, one per variable (empty: as written)
  bool failed = false;         // some run of the set diverged or was refused
  double objective = 0;        // summed over the set; the penalty when failed
  ErrorStats sum;              // peak, mean, rms, ise summed over the set
  std::vector<double> violations;  // one per TuneConstraints::names(), <= 0 met (relative)
  bool feasible = true;
  std::vector<ScenarioOutcome> scenarios;
  bool figures = false;  // the loop figures were computed
  double totalViolation() const;
};

class Evaluator {
 public:
  // threads: 0 = one per hardware thread.
  Evaluator(const TuneSpec& spec, int threads);
  ~Evaluator();
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  // The set with these values (natural units, in variable order); `parallel`
  // false runs the set on the calling thread (the optimiser's starts run in parallel).
  // The loop figures (margins, K_v) are computed when a constraint needs them or
  // when `figures` is true (for the report).
  // `distribute`: the scenarios are spread over the ranks (setRanks), every rank
  // calling this together and all returning the same evaluation.
  Evaluation evaluate(const std::vector<double>& values, bool parallel = true, bool figures = false,
                      bool distribute = false) const;
  // The set as its files are written (with the loop figures; distributed over the ranks).
  Evaluation evaluateAsWritten() const;

  // The objective of a failed evaluation lies between penalty() and 2 penalty():
  // 10x the objective as written (the yardstick; 1 if that failed too), times
  // 2 - the share of the path the failed runs got through before diverging, so
  // that even among unstable trials the optimiser sees which way is better.
  void setPenaltyBase(double base) { penaltyBase_ = base; }
  double penalty() const { return 10.0 * penaltyBase_; }
  int threads() const { return threads_; }
  void setCancel(const std::atomic<bool>* c) { cancel_ = c; }
  void setRanks(const Ranks* r) { ranks_ = r && r->size() > 1 ? r : nullptr; }

 private:
  struct Slot;
  Evaluation run(const std::vector<double>* values, bool parallel, bool figures, bool distribute) const;
  ScenarioOutcome runOne(std::size_t j, const std::vector<double>* values, bool figures) const;
  bool constraintsNeedFigures_ = false;
  const TuneSpec& spec_;
  int threads_ = 1;
  double penaltyBase_ = 1.0;
  const std::atomic<bool>* cancel_ = nullptr;
  const Ranks* ranks_ = nullptr;
  std::vector<Scenario> runnable_;  // the set without compared models (metrics only)
  std::vector<double> duration_;    // path length / feed of each scenario (s)
  struct SlotPool;
  std::unique_ptr<SlotPool> slots_;
};

// The objective's statistic of one set of error figures.
double objectiveOf(Objective o, const ErrorStats& e);

}  // namespace cl::tune
