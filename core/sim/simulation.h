// The simulation engine: runs a scenario to a trace and metrics. Used the same
// way by the CLI, the GUI worker thread, the study runner and the tests.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "geometry/curve.h"
#include "sim/run_budget.h"
#include "sim/scenario.h"

namespace cl {

namespace sim {
class TraceSink;
}

// One row per sample of the last pass (structure of arrays).
struct Trace {
  int naxes = 2;
  std::vector<double> t;
  std::vector<double> ref[3], refVel[3], refAcc[3];
  std::vector<double> refU;
  std::vector<double> pos[3];   // true table positions
  std::vector<double> meas[3];  // measured positions (equal to pos without sensor effects)
  std::vector<double> err[3];   // tracking errors ref - meas
  std::vector<double> u[3];     // control effort (plant input after saturation)
  std::vector<double> epsReal;        // distance to the true path, >= 0
  std::vector<double> epsRealSigned;  // SPEC sign convention
  std::vector<double> nearestU;       // parameter of the nearest path point
  std::vector<double> epsControl;     // estimate used by the contour controller (0 if none)
  struct Model {
    std::string name;
    std::vector<double> eps;
  };
  std::vector<Model> models;  // compare_estimators, in scenario order
  std::size_t size() const { return t.size(); }
};

struct ErrorStats {
  double peak = 0, mean = 0, rms = 0, ise = 0;  // ise = sum of squares (mm^2), seed 001
};

struct PassMetrics {
  int pass = 0;  // 1-based
  ErrorStats contour;
};

struct Metrics {
  std::size_t samples = 0;
  std::size_t feedSamples = 0;         // samples counted in the metrics (rapid moves are not)
  ErrorStats contour;                  // real contour error, last pass
  ErrorStats tracking[3];              // per axis
  double effortRms[3] = {0, 0, 0};
  double effortPeak[3] = {0, 0, 0};
  struct EstimatorScore {
    std::string name;
    double peakDiff = 0, iseDiff = 0;  // of (estimate - real signed), seed 001 Tables 3-4
  };
  std::vector<EstimatorScore> estimators;
  std::vector<PassMetrics> iterations;  // one per pass (the learning curve)
  double pathLength = 0, duration = 0;
  double maxChordError = 0;  // largest chord error of the knot polygon, mm
};

struct SimResult {
  Trace trace;
  Metrics metrics;
};

struct SimOptions {
  // Cooperative cancellation: checked between chunks of samples; throws Cancelled.
  const std::atomic<bool>* cancel = nullptr;
  // Progress in [0, 1] over all passes; called from the simulating thread.
  std::function<void(double)> progress;
  bool recordTrace = true;  // false: metrics only (studies)
  // Size limits checked before anything per sample is allocated (sim/run_budget.h);
  // a run beyond them throws RunBudgetError naming the key and the estimate.
  sim::RunBudget budget;
  // Receives every row of the last pass while the run goes (sim/trace_recorder.h),
  // e.g. to write trace.csv without keeping the trace. Null: none.
  sim::TraceSink* sink = nullptr;
};

// Buffers kept between runs by a caller that runs many (an optimiser, the GUI's
// live tuning, a study worker): a run into a workspace reuses their capacity
// instead of allocating again. Runs without a trace and without compared models
// store nothing per sample at all.
class SimWorkspace {
 public:
  SimWorkspace();
  ~SimWorkspace();
  SimWorkspace(const SimWorkspace&) = delete;
  SimWorkspace& operator=(const SimWorkspace&) = delete;
  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// The path the scenario describes (file names resolved against scenario.baseDir).
// With `located` (the "path" node of the scenario file) errors point into the
// file; without, they name the keys only. The file readers' warnings go to `warn`
// when given (the GUI shows them).
std::unique_ptr<geo::Curve> buildScenarioPath(const Scenario& s, const JsonNode* located = nullptr,
                                              const std::function<void(const std::string&)>& warn = {});

// Runs the scenario: a composition of the stages in core/sim -- the reference
// (reference_stage.h), the axis runtimes and the per-sample control step
// (control_step.h), the exact contour error (exact_error.h), trace recording
// (trace_recorder.h), metrics (run_metrics.h) and the compared models
// (batch_estimators.h). Throws InputError for bad settings (RunBudgetError for a
// run beyond opt.budget), UnstableError when the run diverges, Cancelled when
// cancelled.
SimResult simulate(const Scenario& s, const SimOptions& opt = {});
// Same, with a path already built (the GUI and studies reuse one path).
SimResult simulate(const Scenario& s, const geo::Curve& path, const SimOptions& opt = {});
// Same, reusing the buffers of `ws` (one workspace per thread).
SimResult simulate(const Scenario& s, const geo::Curve& path, const SimOptions& opt, SimWorkspace& ws);

// Peak, mean, RMS and ISE of e over the samples where `counted` is nonzero (all
// samples when null).
ErrorStats errorStats(const std::vector<double>& e, const std::vector<char>* counted = nullptr);

}  // namespace cl
