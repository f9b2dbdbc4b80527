// Runs the cases of a study on a pool of threads. Each case is independent (its own
// scenario; the curves are immutable and shared), and results are stored by case
// index, so the output is the same whatever the number of threads.
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "io/results_io.h"
#include "sim/simulation.h"
#include "study/study.h"

namespace cl::study {

std::string metricKeyFor(const StudySpec& spec, const StudyCase& c, const std::string& key) {
  std::string out = key;
  auto replace = [&out](const std::string& what, const std::string& with) {
    for (std::size_t at = out.find(what); at != std::string::npos; at = out.find(what, at + with.size()))
      out.replace(at, what.size(), with);
  };
  replace("{estimator}", c.estimator);
  replace("{path}", spec.paths[c.path].label);
  return out;
}

namespace {

CaseResult runCase(const StudySpec& spec, const StudyCase& c, const RunOptions& ro) {
  CaseResult r;
  SimOptions opt;
  opt.recordTrace = false;
  opt.cancel = ro.cancel;
  opt.budget.maxSamples = ro.maxSamples;
  try {
    SimResult sr = simulate(c.scenario, *spec.paths[c.path].curve, opt);
    Json m = io::metricsJson(c.scenario, sr.metrics);
    for (const auto& metric : spec.metrics) {
      const Json* v = io::metricAt(m, metricKeyFor(spec, c, metric.key));
      r.values.push_back(v && v->is_number() ? v->get<double>() : std::numeric_limits<double>::quiet_NaN());
    }
  } catch (const UnstableError& e) {
    r.unstable = true;
    r.message = e.what();
    r.values.assign(spec.metrics.size(), std::numeric_limits<double>::quiet_NaN());
  }
  return r;
}

// Every rank sends its cases' results (or the error that stopped it) and takes the
// others'; an error anywhere stops every rank (each names it).
void exchangeResults(const Ranks& ranks, const std::vector<std::size_t>& mine, std::exception_ptr& error,
                     std::vector<CaseResult>& results) {
  Packer p;
  std::string what;
  if (error) {
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      what = e.what();
    }
  }
  p.str(what);
  p.num(static_cast<double>(error ? 0 : mine.size()));
  for (std::size_t k = 0; !error && k < mine.size(); ++k) {
    const CaseResult& r = results[mine[k]];
    p.num(static_cast<double>(mine[k]));
    p.num(r.unstable ? 1 : 0);
    p.str(r.message);
    p.num(static_cast<double>(r.values.size()));
    for (double v : r.values) p.num(v);
  }
  const std::vector<std::string> all = ranks.allGather(p.bytes());
  for (int from = 0; from < static_cast<int>(all.size()); ++from) {
    Unpacker u(all[from]);
    const std::string err = u.str();
    if (!err.empty() && !error) error = std::make_exception_ptr(InputError({}, "rank " + std::to_string(from) + ": " + err));
    const auto count = static_cast<std::size_t>(u.num());
    for (std::size_t k = 0; k < count; ++k) {
      CaseResult& r = results[static_cast<std::size_t>(u.num())];
      r.unstable = u.num() != 0;
      r.message = u.str();
      r.values.resize(static_cast<std::size_t>(u.num()));
      for (double& v : r.values) v = u.num();
    }
  }
}

}  // namespace

std::vector<CaseResult> runStudy(const StudySpec& spec, const RunOptions& opt) {
  const std::size_t n = spec.cases.size();
  std::vector<CaseResult> results(n);
  int threads = opt.threads > 0 ? opt.threads : spec.threads;
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(n, 1)));

  const Ranks* ranks = opt.ranks && opt.ranks->size() > 1 ? opt.ranks : nullptr;
  std::vector<std::size_t> mine;  // the cases this process runs
  for (std::size_t i = 0; i < n; ++i)
    if (!ranks || ranks->owns(i)) mine.push_back(i);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex errMutex;
  std::exception_ptr firstError;
  std::atomic<bool> stop{false};
  auto worker = [&] {
    for (;;) {
      if (stop.load() || (opt.cancel && opt.cancel->load())) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= mine.size()) return;
      const std::size_t i = mine[k];
      try {
        results[i] = runCase(spec, spec.cases[i], opt);
      } catch (...) {
        // Bad settings that only the engine detects, or Cancelled: stop everyone.
        std::lock_guard<std::mutex> lock(errMutex);
        if (!firstError) firstError = std::current_exception();
        stop.store(true);
        return;
      }
      const std::size_t d = done.fetch_add(1) + 1;
      if (opt.progress) opt.progress(d, n);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (ranks) exchangeResults(*ranks, mine, firstError, results);
  if (firstError) std::rethrow_exception(firstError);
  if (opt.cancel && opt.cancel->load()) throw Cancelled();
  return results;
}

}  // namespace cl::study
