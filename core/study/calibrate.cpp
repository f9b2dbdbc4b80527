// One-parameter calibration against published numbers (calibrate.h).
#include "study/calibrate.h"

#include <boost/math/tools/minima.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "io/results_io.h"
#include "sim/simulation.h"
#include "util/error.h"

namespace cl::study {

namespace {

constexpr double kMissing = 1e6;  // cost of one target whose run diverged or lacks the number

// ln(ours / paper) per target, in case order; NaN where there is no usable number.
std::vector<double> logRatios(const CalibrationSpec& spec, const std::vector<std::vector<double>>& ours) {
  std::vector<double> r;
  for (std::size_t c = 0; c < spec.cases.size(); ++c)
    for (std::size_t t = 0; t < spec.cases[c].targets.size(); ++t) {
      const double o = ours[c][t], p = spec.cases[c].targets[t].second;
      r.push_back(std::isfinite(o) && o > 0 && p > 0 ? std::log(o / p) : std::numeric_limits<double>::quiet_NaN());
    }
  return r;
}

}  // namespace

std::function<void(Scenario&, double)> scaleAxisPlants(std::string key) {
  return [key = std::move(key)](Scenario& s, double x) {
    for (AxisSpec& a : s.axes)
      if (a.plant.values.has(key)) a.plant.values.set(key, a.plant.values.get(key) * x);
  };
}

std::vector<std::vector<double>> evaluateCalibration(const CalibrationSpec& spec, double x) {
  std::vector<std::vector<double>> ours;
  SimOptions opt;
  opt.recordTrace = false;
  for (const CalibrationCase& c : spec.cases) {
    std::vector<double> row(c.targets.size(), std::numeric_limits<double>::quiet_NaN());
    Scenario s = c.scenario;
    spec.apply(s, x);
    try {
      SimResult r = simulate(s, *c.path, opt);
      Json m = io::metricsJson(s, r.metrics);
      for (std::size_t t = 0; t < c.targets.size(); ++t) {
        const Json* v = io::metricAt(m, c.targets[t].first);
        if (v && v->is_number()) row[t] = v->get<double>();
      }
    } catch (const UnstableError&) {
      // left NaN: the cost makes this value a poor fit
    }
    ours.push_back(std::move(row));
  }
  return ours;
}

double calibrationCost(const CalibrationSpec& spec, const std::vector<std::vector<double>>& ours) {
  double cost = 0.0;
  for (double r : logRatios(spec, ours)) cost += std::isfinite(r) ? r * r : kMissing;
  return cost;
}

CalibrationResult calibrate(const CalibrationSpec& spec) {
  std::size_t targets = 0;
  for (const auto& c : spec.cases) targets += c.targets.size();
  if (targets == 0 || !spec.apply) throw InputError({}, "calibration: no published numbers to fit");
  if (!(spec.lo > 0 && spec.lo < spec.hi) || spec.gridPoints < 3)
    throw InputError({}, "calibration: the bounds must satisfy 0 < lo < hi (and at least 3 grid points)");

  CalibrationResult res;
  auto cost = [&](double logx) {
    ++res.evaluations;
    return calibrationCost(spec, evaluateCalibration(spec, std::exp(logx)));
  };

  // Coarse scan on a log grid: the cost of a simulated table need not be convex
  // over decades of the parameter, so Brent gets the bracket of the best grid point.
  const double a = std::log(spec.lo), b = std::log(spec.hi);
  const int n = spec.gridPoints;
  auto gridAt = [&](int i) { return a + (b - a) * i / (n - 1); };
  int best = 0;
  double bestCost = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const double c = cost(gridAt(i));
    if (c < bestCost) bestCost = c, best = i;
  }
  const double lo = gridAt(std::max(best - 1, 0)), hi = gridAt(std::min(best + 1, n - 1));
  std::uintmax_t maxIter = 200;
  const auto [logx, c] = boost::math::tools::brent_find_minima(cost, lo, hi, spec.bits, maxIter);
  res.value = std::exp(logx);
  res.cost = c;
  res.ours = evaluateCalibration(spec, res.value);

  // Standard error of ln x: the residuals r_i(ln x) linearised at the optimum,
  // var = s^2 / (J^T J) with s^2 = cost / (m - 1) (one parameter, m targets).
  const double h = 1e-3;
  const std::vector<double> rp = logRatios(spec, evaluateCalibration(spec, std::exp(logx + h)));
  const std::vector<double> rm = logRatios(spec, evaluateCalibration(spec, std::exp(logx - h)));
  double jtj = 0.0;
  for (std::size_t i = 0; i < rp.size(); ++i)
    if (std::isfinite(rp[i]) && std::isfinite(rm[i])) jtj += std::pow((rp[i] - rm[i]) / (2 * h), 2);
  const double s2 = targets > 1 ? res.cost / static_cast<double>(targets - 1) : 0.0;
  res.logStdError = jtj > 0 ? std::sqrt(s2 / jtj) : std::numeric_limits<double>::infinity();
  return res;
}

}  // namespace cl::study
