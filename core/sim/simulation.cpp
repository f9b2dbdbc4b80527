// The simulation: the stages of core/sim composed into a run. Per pass, sample by
// sample: reference -> control step (estimate, contour correction, axis
// controllers, load, plants) -> exact contour error -> metrics (and the trace row);
// after the last pass the compared models run on the recorded trace.
#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "analysis/machine_errors.h"
#include "gcode/path_import.h"
#include "geometry/path_json.h"
#include "sim/batch_estimators.h"
#include "sim/control_step.h"
#include "sim/exact_error.h"
#include "sim/reference_stage.h"
#include "sim/run_metrics.h"
#include "sim/trace_recorder.h"

namespace cl {

std::unique_ptr<geo::Curve> buildScenarioPath(const Scenario& s, const JsonNode* located,
                                              const std::function<void(const std::string&)>& warn) {
  geo::PathFileImporter importer = [&warn](const JsonNode& n, std::string_view type, const std::string& base) {
    return warn ? io::importPath(n, type, base, warn) : io::importPath(n, type, base);
  };
  if (located) return geo::buildPath(*located, s.baseDir, importer);
  // Without the file, wrap the object so that messages still say "path.radius".
  auto doc = JsonDoc::fromJson(Json{{"path", s.path}}, "");
  return geo::buildPath(doc->root().at("path"), s.baseDir, importer);
}

ErrorStats errorStats(const std::vector<double>& e, const std::vector<char>* counted) {
  ErrorStats st;
  double sum = 0, sq = 0, peak = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (counted && !(*counted)[k]) continue;
    double a = std::fabs(e[k]);
    sum += a;
    sq += e[k] * e[k];
    peak = std::max(peak, a);
    ++n;
  }
  if (n == 0) return st;
  st.peak = peak;
  st.mean = sum / static_cast<double>(n);
  st.ise = sq;
  st.rms = std::sqrt(sq / static_cast<double>(n));
  return st;
}

struct SimWorkspace::Impl {
  sim::ReferenceStage reference;
  sim::TraceRecorder recorder;
  Trace rows;  // the recorded rows when the result carries no trace
};

SimWorkspace::SimWorkspace() : impl_(std::make_unique<Impl>()) {}
SimWorkspace::~SimWorkspace() = default;

namespace {

std::string unstableMessage(double limit, double t) {
  std::ostringstream m;
  m << "unstable: |error| exceeded " << limit << " mm at t = " << t << " s";
  return m.str();
}

void requireAxes(const Scenario& s, const geo::Curve& path) {
  const int naxes = s.naxes();
  if (naxes < 2 || naxes > 3) throw InputError({}, "axes: need x and y (and optionally z)");
  if (path.dim() == 3 && naxes < 3) throw InputError({}, "the path is 3-D but the scenario has no z axis");
}

}  // namespace

SimResult simulate(const Scenario& s, const SimOptions& opt) {
  auto path = buildScenarioPath(s);
  return simulate(s, *path, opt);
}

SimResult simulate(const Scenario& s, const geo::Curve& path, const SimOptions& opt) {
  SimWorkspace ws;
  return simulate(s, path, opt, ws);
}

SimResult simulate(const Scenario& s, const geo::Curve& path, const SimOptions& opt, SimWorkspace& ws) {
  requireAxes(s, path);
  SimWorkspace::Impl& w = ws.impl();
  const double T = s.T();
  const int naxes = s.naxes();
  const int passes = s.iterations();
  const std::size_t nModels = s.compareEstimators.size();

  // Reference: planned now, knots streamed pass by pass (kept after the first of several).
  sim::ReferenceStage& ref = w.reference;
  ref.plan(s, path);
  ref.setRecording(passes > 1);

  // Budget: refuse a run beyond the limits before anything per sample is allocated.
  const bool keepRows = opt.recordTrace || nModels > 0;
  const bool machineErrors = s.machine.any();  // the compared models read the rows
  const double bytesPerSample = (keepRows ? sim::traceBytesPerSample(naxes, nModels) : 0.0) +
                                (passes > 1 ? static_cast<double>(sizeof(motion::Knot)) : 0.0);
  const sim::RunEstimate estimate = sim::estimateRun(s, ref, bytesPerSample);
  sim::checkRunBudget(s, estimate, opt.budget);
  const std::size_t capacity = static_cast<std::size_t>(estimate.knotSamples + estimate.settleSamples);

  sim::ControlStep control(s, path);
  sim::ExactErrorStage exact(path);
  sim::MetricsStage metrics(naxes);
  sim::TraceRecorder& recorder = w.recorder;
  SimResult res;
  Trace& rows = opt.recordTrace ? res.trace : w.rows;
  const double divergence = s.simParams().divergenceLimit;
  const double perPass = std::max(1.0, estimate.knotSamples + estimate.settleSamples);
  double lastT = 0;

  for (int pass = 1; pass <= passes; ++pass) {
    sim::TraceSink* sink = pass == passes ? opt.sink : nullptr;
    ref.restart();
    if (keepRows) recorder.begin(rows, naxes, nModels, capacity);
    metrics.beginPass();
    exact.reset();
    sim::RefSample rs;
    std::size_t k = 0;
    for (; ref.next(rs); ++k) {
      if (k == 0) control.reset(rs.knot->p, pass);
      if ((k & 4095) == 0) {
        if (opt.cancel && opt.cancel->load(std::memory_order_relaxed)) throw Cancelled();
        if (opt.progress)
          opt.progress((static_cast<double>(pass - 1) + std::min(1.0, static_cast<double>(k) / perPass)) / passes);
      }
      const sim::StepResult r = control.step(k, *rs.knot, rs.settling);
      // Geometric machine errors (issue 14): the loop does not see them, the tool
      // position does; tracking and contour errors are those of the actual position.
      const Vec3 actual = machineErrors ? s.machine.actual(r.truePos) : r.truePos;
      const sim::ExactError ee = exact(actual);
      double err[3] = {0, 0, 0};
      for (int a = 0; a < naxes; ++a) err[a] = r.state.ref[a] - actual[a];
      metrics.add(sim::MetricSample{rs.counted, ee.distance, err, r.applied.data()});
      if (keepRows || sink) {
        const sim::TraceRow row{r.state.t,  r.state.refU, &r.state, actual.data(), r.applied.data(),
                                ee.distance, ee.signedEps, ee.u,     r.epsControl,    rs.counted};
        if (keepRows) recorder.add(row);
        if (sink) sink->row(row);
      }
      for (int a = 0; a < naxes; ++a)
        if (!(std::fabs(err[a]) <= divergence)) throw UnstableError(unstableMessage(divergence, r.state.t));
      lastT = r.state.t;
    }
    metrics.endPass(pass, res.metrics);
    control.endPass(pass);
  }
  if (opt.progress) opt.progress(1.0);

  Metrics& m = res.metrics;
  if (nModels > 0) {
    sim::BatchInput in{recorder.view(T), &rows.epsRealSigned, recorder.counted(), control.estimatorContext()};
    sim::runBatchEstimators(s, in, rows.models, m.estimators);
  }
  metrics.finish(m);
  m.pathLength = ref.pathLength();
  m.duration = lastT;
  m.maxChordError = ref.maxChordError();
  return res;
}

}  // namespace cl
