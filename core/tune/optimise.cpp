#include "tune/optimise.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <thread>

namespace cl::tune {

namespace {

nlopt::algorithm nloptAlgorithm(Algorithm a) {
  switch (a) {
    case Algorithm::Bobyqa: return nlopt::LN_BOBYQA;
    case Algorithm::NelderMead: return nlopt::LN_NELDERMEAD;
    case Algorithm::Crs2: return nlopt::GN_CRS2_LM;
    case Algorithm::Isres: return nlopt::GN_ISRES;
    case Algorithm::Cobyla: return nlopt::LN_COBYLA;
  }
  return nlopt::LN_BOBYQA;
}

bool nativeConstraints(Algorithm a) { return a == Algorithm::Cobyla || a == Algorithm::Isres; }

// The optimiser's coordinate of a variable: log10 of the value on a log scale.
double toZ(const TuneVariable& v, double x) { return v.log ? std::log10(x) : x; }
double toX(const TuneVariable& v, double z) { return std::clamp(v.log ? std::pow(10.0, z) : z, v.min, v.max); }

double totalViolation(const HistoryRow& r) {
  double t = 0;
  for (double v : r.violations) t += std::max(0.0, v);
  return t;
}

// Whether a is a better choice than b: feasible before infeasible; among the
// feasible the smaller objective, among the infeasible one that ran before one that
// failed, then the smaller violation. Ties keep the earlier row.
bool better(const HistoryRow& a, const HistoryRow& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (!a.feasible) {
    const bool fa = a.status != "ok", fb = b.status != "ok";
    if (fa != fb) return !fa;
    const double va = totalViolation(a), vb = totalViolation(b);
    if (va != vb) return va < vb;
  }
  return a.objective < b.objective;
}

std::string firstStatus(const Evaluation& e) {
  for (const auto& s : e.scenarios)
    if (s.status != "ok") return s.status;
  return "ok";
}

// One start: its own NLopt object, history and best evaluation.
struct StartRun {
  const TuneSpec* spec = nullptr;
  const Evaluator* evaluator = nullptr;
  const TuneOptions* opt = nullptr;
  std::atomic<int>* done = nullptr;
  int total = 0;
  int index = 0;
  int budget = 0;
  bool parallel = true;
  bool distribute = false;  // the scenarios of each evaluation spread over the ranks
  double penaltyWeight = 0;  // L1 penalty per unit of relative violation (non-native algorithms)
  std::vector<HistoryRow> rows;
  std::vector<double> lastZ;
  Evaluation last;
  bool cancelled = false;
  std::string note;
  nlopt::opt* nl = nullptr;

  const Evaluation& at(const std::vector<double>& z) {
    if (!rows.empty() && z == lastZ) return last;
    std::vector<double> x(z.size());
    for (std::size_t i = 0; i < z.size(); ++i) x[i] = toX(spec->variables[i], z[i]);
    last = evaluator->evaluate(x, parallel, false, distribute);
    lastZ = z;
    HistoryRow r{index, last.values, last.objective, last.violations, last.feasible, firstStatus(last)};
    if (opt->evaluated) opt->evaluated(r);
    rows.push_back(std::move(r));
    const int d = done->fetch_add(1) + 1;
    if (opt->progress) opt->progress(d, total);
    return last;
  }

  static double objective(const std::vector<double>& z, std::vector<double>& grad, void* data) {
    (void)grad;  // derivative-free algorithms only
    auto* self = static_cast<StartRun*>(data);
    try {
      const Evaluation& e = self->at(z);
      double f = e.objective;
      if (self->penaltyWeight > 0) f += self->penaltyWeight * e.totalViolation();
      return f;
    } catch (const Cancelled&) {
      self->cancelled = true;
      self->nl->force_stop();
      return std::numeric_limits<double>::infinity();
    }
  }

  static void constraints(unsigned m, double* result, unsigned n, const double* z, double* grad, void* data) {
    (void)grad;
    auto* self = static_cast<StartRun*>(data);
    try {
      const Evaluation& e = self->at(std::vector<double>(z, z + n));
      for (unsigned i = 0; i < m; ++i) result[i] = e.violations[i];
    } catch (const Cancelled&) {
      self->cancelled = true;
      self->nl->force_stop();
      for (unsigned i = 0; i < m; ++i) result[i] = 0;
    }
  }

  void run(const std::vector<double>& x0) {
    const std::size_t n = spec->variables.size();
    nlopt::opt o(nloptAlgorithm(spec->algorithm), static_cast<unsigned>(n));
    nl = &o;
    nlopt::srand(spec->seed + static_cast<unsigned long>(index));  // thread-local in NLopt
    std::vector<double> lb(n), ub(n), z(n), step(n);
    for (std::size_t i = 0; i < n; ++i) {
      const TuneVariable& v = spec->variables[i];
      lb[i] = toZ(v, v.min);
      ub[i] = toZ(v, v.max);
      z[i] = std::clamp(toZ(v, x0[i]), lb[i], ub[i]);
      step[i] = 0.1 * (ub[i] - lb[i]);
    }
    o.set_lower_bounds(lb);
    o.set_upper_bounds(ub);
    o.set_min_objective(&StartRun::objective, this);
    if (nativeConstraints(spec->algorithm) && spec->constraints.any()) {
      const std::vector<double> tol(spec->constraints.names().size(), 0.0);
      o.add_inequality_mconstraint(&StartRun::constraints, this, tol);
    }
    o.set_maxeval(budget);
    o.set_xtol_rel(1e-6);
    if (spec->algorithm != Algorithm::Crs2 && spec->algorithm != Algorithm::Isres) o.set_initial_step(step);
    double f = 0;
    try {
      const nlopt::result r = o.optimize(z, f);
      if (r == nlopt::MAXEVAL_REACHED) note = "evaluation budget used up";
      else if (r == nlopt::XTOL_REACHED || r == nlopt::FTOL_REACHED || r == nlopt::SUCCESS) note = "converged";
      else note = "stopped (NLopt result " + std::to_string(static_cast<int>(r)) + ")";
    } catch (const nlopt::forced_stop&) {
      note = "stopped";
    } catch (const nlopt::roundoff_limited&) {
      note = "stopped by round-off";
    } catch (const std::runtime_error& e) {
      if (!cancelled) note = std::string("NLopt: ") + e.what();
    }
    nl = nullptr;
  }
};

// With several ranks and several starts: every rank sends the history rows and stop
// notes of the starts it ran and takes the others', so all ranks hold every start.
void exchangeStarts(const Ranks& ranks, const TuneSpec& spec, std::vector<StartRun>& runs) {
  Packer p;
  for (const StartRun& r : runs) {
    if (!ranks.owns(static_cast<std::size_t>(r.index))) continue;
    p.num(r.index);
    p.str(r.note);
    p.num(r.cancelled ? 1 : 0);
    p.num(static_cast<double>(r.rows.size()));
    for (const HistoryRow& h : r.rows) {
      for (double v : h.values) p.num(v);
      p.num(h.objective);
      for (double v : h.violations) p.num(v);
      p.num(h.feasible ? 1 : 0);
      p.str(h.status);
    }
  }
  const std::size_t nv = spec.variables.size(), nc = spec.constraints.names().size();
  for (const std::string& bytes : ranks.allGather(p.bytes())) {
    Unpacker u(bytes);
    while (!u.done()) {
      StartRun& r = runs[static_cast<std::size_t>(u.num())];
      r.note = u.str();
      r.cancelled = u.num() != 0;
      r.rows.resize(static_cast<std::size_t>(u.num()));
      for (HistoryRow& h : r.rows) {
        h.start = r.index;
        h.values.resize(nv);
        for (double& v : h.values) v = u.num();
        h.objective = u.num();
        h.violations.resize(nc);
        for (double& v : h.violations) v = u.num();
        h.feasible = u.num() != 0;
        h.status = u.str();
      }
    }
  }
}

}  // namespace

std::vector<double> startValues(const TuneSpec& spec) {
  std::vector<double> x;
  const Scenario& s = spec.scenarios.front().loaded.scenario;
  for (const auto& v : spec.variables) {
    double c = currentValue(s, v.targets[0]);
    if (!std::isfinite(c)) c = v.log ? std::sqrt(v.min * v.max) : 0.5 * (v.min + v.max);
    x.push_back(std::clamp(c, v.min, v.max));
  }
  return x;
}

TuneResult runTune(const TuneSpec& spec, const TuneOptions& opt) {
  const int threads = opt.threads > 0 ? opt.threads : spec.threads;
  Evaluator ev(spec, threads);
  ev.setCancel(opt.cancel);
  const Ranks* ranks = opt.ranks && opt.ranks->size() > 1 ? opt.ranks : nullptr;
  ev.setRanks(ranks);
  TuneResult res;
  res.before = ev.evaluateAsWritten();
  ev.setPenaltyBase(!res.before.failed && res.before.objective > 0 ? res.before.objective : 1.0);
  res.start = startValues(spec);

  const int starts = std::min(spec.starts, spec.maxEvaluations);
  std::vector<StartRun> runs(static_cast<std::size_t>(starts));
  std::vector<std::vector<double>> x0(static_cast<std::size_t>(starts));
  std::atomic<int> done{0};
  for (int i = 0; i < starts; ++i) {
    StartRun& r = runs[static_cast<std::size_t>(i)];
    r.spec = &spec;
    r.evaluator = &ev;
    r.opt = &opt;
    r.done = &done;
    r.total = spec.maxEvaluations;
    r.index = i;
    r.budget = spec.maxEvaluations / starts + (i < spec.maxEvaluations % starts ? 1 : 0);
    r.parallel = starts == 1;
    r.distribute = ranks && starts == 1;
    if (!nativeConstraints(spec.algorithm) && spec.constraints.any()) r.penaltyWeight = ev.penalty();  // 10x the objective as written per unit of relative violation
    // Start 0 from the scenario; the others from points drawn from the seed.
    x0[i] = res.start;
    if (i > 0) {
      std::mt19937 gen(spec.seed + static_cast<std::uint32_t>(i));
      for (std::size_t k = 0; k < spec.variables.size(); ++k) {
        const TuneVariable& v = spec.variables[k];
        const double u = static_cast<double>(gen()) / 4294967296.0;
        x0[i][k] = toX(v, toZ(v, v.min) + u * (toZ(v, v.max) - toZ(v, v.min)));
      }
    }
  }
  if (starts == 1) {
    runs[0].run(x0[0]);
  } else {
    // The starts share the threads (and the ranks: each runs the starts it owns);
    // each start runs its set on its own thread.
    std::vector<int> mine;
    for (int i = 0; i < starts; ++i)
      if (!ranks || ranks->owns(static_cast<std::size_t>(i))) mine.push_back(i);
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t k = next.fetch_add(1); k < mine.size(); k = next.fetch_add(1)) runs[mine[k]].run(x0[mine[k]]);
    };
    const int nThreads = std::min(static_cast<int>(mine.size()), ev.threads());
    std::vector<std::thread> pool;
    for (int t = 1; t < nThreads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (ranks) exchangeStarts(*ranks, spec, runs);
  }
  for (const auto& r : runs)
    if (r.cancelled) throw Cancelled();
  if (opt.cancel && opt.cancel->load()) throw Cancelled();

  for (auto& r : runs) {
    if (!r.note.empty()) res.notes.push_back("start " + std::to_string(r.index) + ": " + r.note);
    res.history.insert(res.history.end(), r.rows.begin(), r.rows.end());
  }
  res.evaluations = static_cast<int>(res.history.size());
  const HistoryRow* best = nullptr;
  for (const HistoryRow& h : res.history)
    if (!best || better(h, *best)) best = &h;
  // The chosen point again, with the loop figures for the report: a run is
  // deterministic, so this is the evaluation the row records.
  res.best = best ? ev.evaluate(best->values, true, true, true) : res.before;
  res.feasible = res.best.feasible;
  return res;
}

}  // namespace cl::tune
