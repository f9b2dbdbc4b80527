#include "runner/sim_worker.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "io/results_io.h"
#include "runner/validate.h"
#include "sim/simulation.h"
#include "util/error.h"

namespace cl::gui {

namespace {

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Chord tolerance of the drawn reference: fine against the path's size, so the
// polyline is indistinguishable from the curve at any zoom a user reaches.
double drawTolerance(const geo::Curve& c) {
  geo::Vec3 lo, hi;
  double diag = 0;
  if (c.bounds(lo, hi)) {
    diag = (hi - lo).norm();
  } else {
    diag = std::max(c.length(), (c.end() - c.start()).norm());
  }
  return std::max(diag * 2e-5, 1e-7);
}

}  // namespace

SimWorker::SimWorker(std::shared_ptr<Mailbox> box, QObject* parent) : QObject(parent), box_(std::move(box)) {}

std::shared_ptr<const geo::Curve> SimWorker::pathFor(const RunRequest& req, std::vector<std::string>& warnings) {
  const Scenario& s = req.scenario;
  if (cachedPath_ && cachedJson_ == s.path && cachedBaseDir_ == s.baseDir) {
    warnings = cachedWarnings_;
    return cachedPath_;
  }
  std::shared_ptr<const geo::Curve> path = req.path;
  std::vector<std::string> warn;
  if (!path) path = buildScenarioPath(s, nullptr, [&warn](const std::string& w) { warn.push_back(w); });
  cachedJson_ = s.path;
  cachedBaseDir_ = s.baseDir;
  cachedPath_ = path;
  cachedPolyline_ = path->polyline(drawTolerance(*path));
  cachedWarnings_ = warn;
  warnings = std::move(warn);
  return path;
}

RunOutputPtr SimWorker::run(const RunRequest& req) {
  const Clock::time_point t0 = Clock::now();
  auto out = std::make_shared<RunOutput>();
  out->id = req.id;
  out->scenario = req.scenario;
  out->submitted = req.submitted;
  validateScenario(req.scenario);
  out->path = pathFor(req, out->warnings);
  validateAgainstPath(req.scenario, *out->path);

  SimOptions opt;
  opt.cancel = box_->cancelFlag();
  const quint64 id = req.id;
  Clock::time_point lastReport = t0;
  opt.progress = [this, id, &lastReport](double f) {
    box_->setProgress(f);
    // A signal per chunk would flood the GUI's event queue on long runs.
    if (msSince(lastReport) >= 50.0) {
      lastReport = Clock::now();
      emit progressed(id, f);
    }
  };
  const Clock::time_point ts = Clock::now();
  out->result = simulate(req.scenario, *out->path, opt);
  out->simulateMs = msSince(ts);

  out->metrics = io::metricsJson(req.scenario, out->result.metrics);
  out->referencePolyline = cachedPolyline_;
  const Trace& tr = out->result.trace;
  for (auto& v : out->nearest) v.resize(tr.size());
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const geo::Vec3 p = out->path->point(tr.nearestU[k]);
    for (int a = 0; a < 3; ++a) out->nearest[a][k] = p[a];
  }
  out->totalMs = msSince(t0);
  return out;
}

void SimWorker::drain() {
  while (std::optional<RunRequest> req = box_->take()) {
    emit started(req->id);
    RunFailure fail;
    fail.id = req->id;
    try {
      RunOutputPtr out = run(*req);
      box_->finishRunning();
      emit finished(out);
      continue;
    } catch (const Cancelled&) {
      fail.kind = RunFailure::Kind::Cancelled;
      fail.message = "cancelled";
    } catch (const InputError& e) {
      fail.kind = RunFailure::Kind::BadInput;
      fail.message = e.formatted();
    } catch (const geo::GeometryError& e) {
      fail.kind = RunFailure::Kind::BadInput;
      fail.message = std::string("error: path") + (e.key().empty() ? "" : "." + e.key()) + ": " + e.what();
    } catch (const UnstableError& e) {
      fail.kind = RunFailure::Kind::Unstable;
      fail.message = e.what();
    } catch (const std::exception& e) {
      // Anything else is still the user's scenario that the engine refused; report
      // it instead of letting it escape the thread.
      fail.kind = RunFailure::Kind::Internal;
      fail.message = std::string("error: ") + e.what();
    }
    box_->finishRunning();
    emit failed(fail);
  }
}

}  // namespace cl::gui
