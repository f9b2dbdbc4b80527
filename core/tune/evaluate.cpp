#include "tune/evaluate.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <thread>

#include "sim/run_budget.h"

namespace cl::tune {

// A worker's own copies of the set's scenarios and its simulation buffers: values
// are set into the copies in place, so an evaluation copies nothing.
struct Evaluator::Slot {
  std::vector<Scenario> set;
  std::vector<FiguresCache> figures;  // one per scenario
  SimWorkspace ws;
};

struct Evaluator::SlotPool {
  std::mutex m;
  std::vector<std::unique_ptr<Slot>> free;
  std::unique_ptr<Slot> take(const std::vector<Scenario>& set) {
    {
      std::lock_guard<std::mutex> lock(m);
      if (!free.empty()) {
        auto s = std::move(free.back());
        free.pop_back();
        return s;
      }
    }
    auto s = std::make_unique<Slot>();
    s->set = set;
    s->figures.resize(set.size());
    return s;
  }
  void give(std::unique_ptr<Slot> s) {
    std::lock_guard<std::mutex> lock(m);
    free.push_back(std::move(s));
  }
};

double Evaluation::totalViolation() const {
  double t = 0;
  for (double v : violations) t += std::max(0.0, v);
  return t;
}

double objectiveOf(Objective o, const ErrorStats& e) {
  switch (o) {
    case Objective::Peak: return e.peak;
    case Objective::Ise: return e.ise;
    case Objective::Rms: return e.rms;
    case Objective::Mean: return e.mean;
  }
  return e.peak;
}

Evaluator::Evaluator(const TuneSpec& spec, int threads) : spec_(spec), slots_(std::make_unique<SlotPool>()) {
  threads_ = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (const auto& ts : spec.scenarios) {
    Scenario s = ts.loaded.scenario;
    s.compareEstimators.clear();  // metrics only: nothing stored per sample
    const double feed = s.feedParams().rate;
    duration_.push_back(feed > 0 ? ts.loaded.path->length() / feed : 0.0);
    runnable_.push_back(std::move(s));
  }
  const TuneConstraints& c = spec.constraints;
  constraintsNeedFigures_ = c.phaseMarginDeg || c.gainMarginDb || c.matchAxes;
}

Evaluator::~Evaluator() = default;

ScenarioOutcome Evaluator::runOne(std::size_t j, const std::vector<double>* values, bool figures) const {
  std::unique_ptr<Slot> slot = slots_->take(runnable_);
  Scenario& s = slot->set[j];
  if (values) {
    for (std::size_t i = 0; i < spec_.variables.size(); ++i) setValue(s, spec_.variables[i].targets[j], (*values)[i]);
  } else {
    for (std::size_t i = 0; i < spec_.variables.size(); ++i) {
      const ParamTarget& t = spec_.variables[i].targets[j];
      const ParamValues& orig = targetValues(runnable_[j], t);
      if (orig.has(t.param)) targetValues(s, t).set(t.param, orig.get(t.param));
      else targetValues(s, t).erase(t.param);
    }
  }
  ScenarioOutcome out;
  SimOptions opt;
  opt.recordTrace = false;
  opt.cancel = cancel_;
  try {
    SimResult r = simulate(s, *spec_.scenarios[j].loaded.path, opt, slot->ws);
    out.contour = r.metrics.contour;
    for (int a = 0; a < 3; ++a) out.effortPeak[a] = r.metrics.effortPeak[a];
    if (figures) out.axes = slot->figures[j].get(s);
  } catch (const UnstableError& e) {
    out.status = "unstable";
    out.message = e.what();
    // "unstable: |error| exceeded X mm at t = Y s" (core/sim)
    const std::size_t at = out.message.find("at t = ");
    if (at != std::string::npos) out.failTime = std::strtod(out.message.c_str() + at + 7, nullptr);
  } catch (const sim::RunBudgetError& e) {
    out.status = "budget";
    out.message = e.message();
  } catch (const InputError& e) {
    // Settings the engine refuses at this point (e.g. a gain the models reject).
    out.status = "error";
    out.message = e.message();
  }
  slots_->give(std::move(slot));
  return out;
}

Evaluation Evaluator::evaluate(const std::vector<double>& values, bool parallel, bool figures, bool distribute) const {
  return run(&values, parallel, figures, distribute);
}
Evaluation Evaluator::evaluateAsWritten() const { return run(nullptr, true, true, true); }

namespace {

void pack(Packer& p, const ScenarioOutcome& o) {
  p.str(o.status);
  p.str(o.message);
  p.num(o.failTime);
  for (double v : {o.contour.peak, o.contour.mean, o.contour.rms, o.contour.ise}) p.num(v);
  for (double v : o.effortPeak) p.num(v);
  p.num(static_cast<double>(o.axes.size()));
  for (const AxisFigures& f : o.axes) {
    p.str(f.axis);
    for (double v : {f.hasMargins ? 1.0 : 0.0, f.stable ? 1.0 : 0.0, f.phaseMarginDeg, f.gainMarginDb,
                     f.hasKv ? 1.0 : 0.0, f.kvPerS})
      p.num(v);
  }
}

ScenarioOutcome unpack(Unpacker& u) {
  ScenarioOutcome o;
  o.status = u.str();
  o.message = u.str();
  o.failTime = u.num();
  o.contour.peak = u.num();
  o.contour.mean = u.num();
  o.contour.rms = u.num();
  o.contour.ise = u.num();
  for (double& v : o.effortPeak) v = u.num();
  o.axes.resize(static_cast<std::size_t>(u.num()));
  for (AxisFigures& f : o.axes) {
    f.axis = u.str();
    f.hasMargins = u.num() != 0;
    f.stable = u.num() != 0;
    f.phaseMarginDeg = u.num();
    f.gainMarginDb = u.num();
    f.hasKv = u.num() != 0;
    f.kvPerS = u.num();
  }
  return o;
}

}  // namespace

Evaluation Evaluator::run(const std::vector<double>* values, bool parallel, bool figures, bool distribute) const {
  figures = figures || constraintsNeedFigures_;
  const std::size_t n = runnable_.size();
  Evaluation ev;
  if (values) ev.values = *values;
  ev.scenarios.resize(n);
  const Ranks* ranks = distribute ? ranks_ : nullptr;
  std::vector<std::size_t> mine;  // the scenarios this process runs
  for (std::size_t j = 0; j < n; ++j)
    if (!ranks || ranks->owns(j)) mine.push_back(j);
  const std::size_t m = mine.size();
  const std::size_t nThreads = parallel ? std::min<std::size_t>(static_cast<std::size_t>(threads_), m) : 1;
  if (nThreads <= 1) {
    for (std::size_t j : mine) ev.scenarios[j] = runOne(j, values, figures);
  } else {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t k = next.fetch_add(1); k < m; k = next.fetch_add(1))
        ev.scenarios[mine[k]] = runOne(mine[k], values, figures);
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < nThreads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }
  if (ranks) {
    Packer p;
    for (std::size_t j : mine) pack(p, ev.scenarios[j]);
    const std::vector<std::string> all = ranks->allGather(p.bytes());
    for (std::size_t from = 0; from < all.size(); ++from) {
      Unpacker u(all[from]);
      for (std::size_t j = from; j < n; j += all.size()) ev.scenarios[j] = unpack(u);
    }
  }
  if (cancel_ && cancel_->load()) throw Cancelled();
  ev.figures = figures;

  // Sums in scenario order (independent of the threads).
  for (const auto& o : ev.scenarios) {
    if (o.status != "ok") ev.failed = true;
    ev.sum.peak += o.contour.peak;
    ev.sum.mean += o.contour.mean;
    ev.sum.rms += o.contour.rms;
    ev.sum.ise += o.contour.ise;
  }
  if (ev.failed) {
    double reached = 0;  // share of the path the failed runs got through, averaged
    int nFailed = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const ScenarioOutcome& o = ev.scenarios[j];
      if (o.status == "ok") continue;
      ++nFailed;
      if (o.status == "unstable" && duration_[j] > 0) reached += std::min(1.0, o.failTime / duration_[j]);
    }
    ev.objective = penalty() * (2.0 - reached / nFailed);
  } else {
    ev.objective = objectiveOf(spec_.objective, ev.sum);
  }

  // Constraints, each as a relative violation (<= 0: met).
  const TuneConstraints& c = spec_.constraints;
  auto worst = [&](auto perAxis) {
    double w = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j)
      for (int a = 0; a < runnable_[j].naxes(); ++a) w = std::max(w, perAxis(j, a));
    return w;
  };
  if (c.phaseMarginDeg) {
    ev.violations.push_back(ev.failed ? 1.0 : worst([&](std::size_t j, int a) {
      const AxisFigures& f = ev.scenarios[j].axes[a];
      if (!f.hasMargins) return 1.0;
      const double v = (*c.phaseMarginDeg - f.phaseMarginDeg) / *c.phaseMarginDeg;
      return f.stable ? v : std::max(v, 1.0);  // an unstable loop's margins do not count
    }));
  }
  if (c.gainMarginDb) {
    ev.violations.push_back(ev.failed ? 1.0 : worst([&](std::size_t j, int a) {
      const AxisFigures& f = ev.scenarios[j].axes[a];
      if (!f.hasMargins) return 1.0;
      const double v = (*c.gainMarginDb - f.gainMarginDb) / *c.gainMarginDb;
      return f.stable ? v : std::max(v, 1.0);
    }));
  }
  if (c.effortPeak) {
    ev.violations.push_back(ev.failed ? 1.0 : worst([&](std::size_t j, int a) {
      const double limit = c.effortLimit ? *c.effortLimit
                                         : kSaturationShare * runnable_[j].axes[a].plant.values.get("saturation");
      return ev.scenarios[j].effortPeak[a] / limit - 1.0;
    }));
  }
  if (c.matchAxes) {
    double w = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n && !ev.failed; ++j) {
      double lo = std::numeric_limits<double>::infinity(), hi = 0;
      bool all = true;
      for (const auto& f : ev.scenarios[j].axes) {
        all = all && f.hasKv && f.kvPerS > 0;
        lo = std::min(lo, f.kvPerS);
        hi = std::max(hi, f.kvPerS);
      }
      // Spread of K_v relative to the smallest: 1 % means the largest is 1.01 x the smallest.
      w = std::max(w, all ? (hi - lo) / lo - *c.matchAxes : 1.0);
    }
    ev.violations.push_back(ev.failed ? 1.0 : w);
  }
  ev.feasible = !ev.failed && ev.totalViolation() == 0.0;
  return ev;
}

}  // namespace cl::tune
