#include "cutting/holdout.h"

#include <cmath>
#include <random>

#include "util/error.h"

namespace cl::cutting {

PreparedTests prepareTests(const std::vector<CuttingTest>& tests) {
  PreparedTests out;
  for (const auto& t : tests) {
    Identification id = identify(t.cond, t.fxN, t.fyN);
    if (!id.physical) {
      out.excluded.push_back(t.id);
      out.reasons.push_back(id.reason);
      continue;
    }
    out.tests.push_back(t);
    out.samples.push_back(FitSample{inputsOf(t.cond), id.k});
  }
  return out;
}

std::vector<TestPrediction> predictTests(const CoefficientModel& model, const PreparedTests& data) {
  std::vector<TestPrediction> out;
  out.reserve(data.tests.size());
  for (std::size_t i = 0; i < data.tests.size(); ++i) {
    const CuttingTest& t = data.tests[i];
    TestPrediction p;
    p.identified = data.samples[i].k;
    p.predicted = model.predict(data.samples[i].in);
    p.predictedForces = averageForces(t.cond, p.predicted);
    // Tables 8-10: "errors (%) in average Fx / Fy", relative to the measured value.
    p.fxErrPct = t.fxN != 0.0 ? 100.0 * std::fabs(p.predictedForces.fx - t.fxN) / std::fabs(t.fxN) : NAN;
    p.fyErrPct = t.fyN != 0.0 ? 100.0 * std::fabs(p.predictedForces.fy - t.fyN) / std::fabs(t.fyN) : NAN;
    out.push_back(p);
  }
  return out;
}

ErrorSummary summarize(const std::vector<TestPrediction>& p, const std::vector<bool>& use) {
  ErrorSummary s;
  int nx = 0, ny = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!use.empty() && !use[i]) continue;
    ++s.tests;
    if (std::isfinite(p[i].fxErrPct)) s.fxPct += p[i].fxErrPct, ++nx;
    if (std::isfinite(p[i].fyErrPct)) s.fyPct += p[i].fyErrPct, ++ny;
  }
  s.fxPct = nx ? s.fxPct / nx : 0.0;
  s.fyPct = ny ? s.fyPct / ny : 0.0;
  return s;
}

std::uint64_t netSeed(std::uint64_t studySeed, int k) {
  std::uint64_t z = studySeed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(k + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

HoldoutResult runHoldout(const PreparedTests& data, const HoldoutOptions& opt) {
  const int n = static_cast<int>(data.tests.size());
  if (opt.omit < 0 || n - opt.omit < 2)
    throw InputError({}, "cannot omit " + std::to_string(opt.omit) + " of " + std::to_string(n) +
                             " usable tests: at least 2 must remain for training");
  if (opt.repeats < 0) throw InputError({}, "repeats must be >= 0 (got " + std::to_string(opt.repeats) + ")");

  // Draw the omitted tests: the first `omit` of a seeded Fisher-Yates permutation.
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::mt19937_64 rng(opt.seed);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  std::vector<bool> omitted(static_cast<std::size_t>(n), false);
  HoldoutResult res;
  for (int i = 0; i < opt.omit; ++i) {
    auto idx = static_cast<std::size_t>(order[static_cast<std::size_t>(i)]);
    omitted[idx] = true;
    res.omitted.push_back(data.tests[idx].id);
  }
  std::vector<FitSample> train;
  for (std::size_t i = 0; i < omitted.size(); ++i)
    if (!omitted[i]) train.push_back(data.samples[i]);
  res.trainedOn = static_cast<int>(train.size());

  auto score = [&](const CoefficientModel& m, ErrorSummary& all, ErrorSummary& held) {
    auto p = predictTests(m, data);
    all = summarize(p);
    held = opt.omit > 0 ? summarize(p, omitted) : ErrorSummary{};
  };
  res.lmsAModel = std::make_shared<LmsModel>(fitLms(LmsKind::A, train));
  res.lmsBModel = std::make_shared<LmsModel>(fitLms(LmsKind::B, train));
  score(*res.lmsAModel, res.lmsA, res.lmsAOmitted);
  score(*res.lmsBModel, res.lmsB, res.lmsBOmitted);

  double bestRms = INFINITY;
  for (int k = 0; k < opt.repeats; ++k) {
    MlpOptions mo = opt.mlp;
    mo.seed = netSeed(opt.seed, k);
    NetResult r;
    r.seed = mo.seed;
    auto net = std::make_shared<MlpModel>(fitMlp(train, mo, &r.training));
    score(*net, r.all, r.omitted);
    if (r.training.finalRms < bestRms) {
      bestRms = r.training.finalRms;
      res.bestNet = net;
    }
    res.netAverage.fxPct += r.all.fxPct / opt.repeats;
    res.netAverage.fyPct += r.all.fyPct / opt.repeats;
    res.netAverageOmitted.fxPct += r.omitted.fxPct / opt.repeats;
    res.netAverageOmitted.fyPct += r.omitted.fyPct / opt.repeats;
    res.netAverage.tests = r.all.tests;
    res.netAverageOmitted.tests = r.omitted.tests;
    res.nets.push_back(std::move(r));
    if (opt.progress && !opt.progress(k + 1, opt.repeats)) throw Cancelled();
  }
  return res;
}

}  // namespace cl::cutting
