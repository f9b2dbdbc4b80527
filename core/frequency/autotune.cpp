#include "frequency/autotune.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "frequency/loop.h"
#include "sim/axis_runtime.h"
#include "util/error.h"

namespace cl::freq {

namespace {
constexpr double kPi = std::numbers::pi;

std::string fmtNum(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}
}  // namespace

bool knownRule(const std::string& rule) { return rule == "zn" || rule == "tl" || rule == "no_overshoot"; }

void applyRule(const std::string& rule, double ku, double tu, double& kp, double& ki, double& kd) {
  double ti = 0, td = 0;
  if (rule == "zn") {
    kp = 0.6 * ku;
    ti = tu / 2;
    td = tu / 8;
  } else if (rule == "tl") {
    kp = ku / 2.2;
    ti = 2.2 * tu;
    td = tu / 6.3;
  } else if (rule == "no_overshoot") {
    kp = 0.2 * ku;
    ti = tu / 2;
    td = tu / 3;
  } else {
    throw std::invalid_argument("unknown tuning rule '" + rule + "'");
  }
  ki = kp / ti;
  kd = kp * td;
}

namespace {

// One relay experiment until its limit cycle is steady.
struct Cycle {
  bool steady = false;
  int switches = 0;
  double tu = 0, amplitude = 0, fundamental = 0, relay = 0, elapsed = 0;
  std::complex<double> g;  // Y1 / U1: the plant's response at the cycle's frequency
};

Cycle runRelay(const Scenario& s, int index, double d, double h, double maxTime, int M) {
  const double T = s.T();
  sim::AxisRuntime ax(s.axes[static_cast<std::size_t>(index)], T);
  ax.reset(0.0);
  const std::size_t maxSamples = static_cast<std::size_t>(std::clamp(std::floor(maxTime / T), 1.0, 5e7));
  // y and u from sample `base` on: older samples than the last 2M + 1 periods are
  // dropped now and then, so a long run (an axis that never moves) stays small.
  constexpr std::size_t kTrim = std::size_t{1} << 18;
  std::vector<double> y, u;
  y.reserve(std::min<std::size_t>(maxSamples, 2 * kTrim));
  u.reserve(y.capacity());
  std::size_t base = 0;
  std::vector<std::size_t> rising;  // samples where the relay switches to +d
  double cmd = d;
  Cycle c;
  auto peakOver = [&](std::size_t a, std::size_t b) {
    const auto [lo, hi] = std::minmax_element(y.begin() + static_cast<std::ptrdiff_t>(a - base),
                                              y.begin() + static_cast<std::ptrdiff_t>(b - base));
    return 0.5 * (*hi - *lo);
  };
  std::size_t k = 0;
  for (; k < maxSamples && !c.steady; ++k) {
    const double yk = ax.measured();
    const double e = -yk;
    const double prev = cmd;
    if (e > h) cmd = d;
    else if (e < -h) cmd = -d;
    if (cmd > 0 && prev < 0) {
      rising.push_back(k);
      const std::size_t n = rising.size();
      if (n >= static_cast<std::size_t>(2 * M + 3)) {
        // Steady: the last M periods agree with the M before in period and amplitude.
        const double p1 = static_cast<double>(rising[n - 1] - rising[n - 1 - M]);
        const double p0 = static_cast<double>(rising[n - 1 - M] - rising[n - 1 - 2 * M]);
        const double a1 = peakOver(rising[n - 1 - M], rising[n - 1]);
        const double a0 = peakOver(rising[n - 1 - 2 * M], rising[n - 1 - M]);
        c.steady = std::abs(p1 - p0) <= 0.005 * p1 && a1 > 0 && std::abs(a1 - a0) <= 0.01 * a1;
      }
    }
    y.push_back(yk);
    u.push_back(ax.step(cmd, 0.0));
    if (y.size() >= 2 * kTrim) {
      const std::size_t n = rising.size();
      const std::size_t keep = n >= static_cast<std::size_t>(2 * M + 1) ? rising[n - 1 - 2 * M] : (n ? rising[0] : k);
      const std::size_t drop = std::min(keep - base, y.size() - kTrim);
      if (drop > 0) {
        y.erase(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(drop));
        u.erase(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(drop));
        base += drop;
      }
    }
  }
  c.switches = static_cast<int>(rising.size());
  c.elapsed = static_cast<double>(k) * T;
  if (!c.steady) return c;
  const std::size_t n = rising.size();
  const std::size_t a = rising[n - 1 - M], b = rising[n - 1];
  const double N = static_cast<double>(b - a);
  c.tu = N * T / M;
  c.amplitude = peakOver(a, b);
  // Fundamentals of y and u over exactly M periods (DFT at w = 2 pi / T_u).
  double my = 0, mu = 0;
  for (std::size_t i = a - base; i < b - base; ++i) {
    my += y[i];
    mu += u[i];
  }
  my /= N;
  mu /= N;
  std::complex<double> Y = 0, U = 0;
  const double w = 2 * kPi / c.tu;
  for (std::size_t i = a - base; i < b - base; ++i) {
    const std::complex<double> e = std::polar(1.0, -w * static_cast<double>(i - (a - base)) * T);
    Y += (y[i] - my) * e;
    U += (u[i] - mu) * e;
  }
  c.fundamental = 2.0 * std::abs(Y) / N;
  c.relay = std::abs(u[b - 1 - base]);
  c.g = Y / U;
  return c;
}

}  // namespace

RelayResult relayAutotune(const Scenario& s, const std::string& axis, const RelaySettings& set,
                          const SourceLoc& where) {
  int index = -1;
  std::string names;
  for (int a = 0; a < s.naxes(); ++a) {
    const std::string& n = s.axes[static_cast<std::size_t>(a)].name;
    if (n == axis) index = a;
    names += (names.empty() ? "" : ", ") + n;
  }
  if (index < 0) throw InputError(where, "unknown axis '" + axis + "': the scenario has " + names);
  RelaySettings use = set;
  std::string relayNote;
  if (set.autoRelay) {
    // Friction adds a dead band the describing function does not know: measured on
    // the default machine (Coulomb 0.2), K_u is 5x too high at d = 1, 5 % at d = 40
    // and 2 % at d = 100. 500 x breakaway keeps the bias near 2 %.
    use.relay = 1.0;
    relayNote = "relay chosen automatically";
    try {
      const LoopModel m = loopModel(s, index);
      if (m.breakaway > 0) {
        use.relay = std::max(1.0, 500.0 * m.breakaway);
        relayNote += ": 500 x the breakaway friction " + fmtNum(m.breakaway);
      } else {
        relayNote += ": 1 (no friction)";
      }
      if (std::isfinite(m.saturation) && use.relay > 0.8 * m.saturation) {
        use.relay = 0.8 * m.saturation;
        relayNote += ", limited to 80 % of the saturation " + fmtNum(m.saturation) +
                     (m.breakaway > 0 ? " (friction is " + fmtNum(100.0 * m.breakaway / use.relay) +
                                            " % of it: K_u reads high)"
                                      : std::string());
      }
    } catch (const InputError&) {
      relayNote += ": 1 (the axis has no linear model to size it by; give --relay)";
    }
  }
  if (!(use.relay > 0) || !std::isfinite(use.relay))
    throw InputError(where, "relay amplitude must be > 0 (got " + fmtNum(use.relay) + ")");
  if (!(set.hysteresis >= 0) || !std::isfinite(set.hysteresis))
    throw InputError(where, "hysteresis must be >= 0 mm (got " + fmtNum(set.hysteresis) + ")");
  if (!knownRule(set.rule)) throw InputError(where, "unknown rule '" + set.rule + "': expected zn, tl or no_overshoot");
  const int M = std::max(2, set.measurePeriods);

  auto failRun = [&](const Cycle& c, double h) {
    const std::string budget = " within " + fmtNum(set.maxTime) + " s of axis time (the autotune's work budget)";
    if (c.switches < 3)
      throw InputError(where, "axis " + axis + " does not oscillate" + budget + " under a relay of " +
                                  fmtNum(use.relay) + " with hysteresis " + fmtNum(h) +
                                  " mm: is its friction above the relay, or the hysteresis wider than it moves?");
    throw InputError(where, "axis " + axis + " does not settle into a steady oscillation" + budget);
  };
  const Cycle c1 = runRelay(s, index, use.relay, set.hysteresis, set.maxTime, M);
  if (!c1.steady) failRun(c1, set.hysteresis);
  RelayResult r;
  r.axis = axis;
  r.rule = set.rule;
  r.tu = c1.tu;
  r.periods = M;
  r.elapsed = c1.elapsed;
  r.amplitude = c1.amplitude;
  r.fundamental = c1.fundamental;
  r.relay = c1.relay;
  r.hysteresis = set.hysteresis;
  r.relayAuto = set.autoRelay;
  r.relayNote = relayNote;
  // The describing function (at_pid): K_u = 4 d / (pi a) with the peak amplitude.
  r.kuDescribing = 4.0 * c1.relay / (kPi * c1.amplitude);
  r.tuDescribing = c1.tu;
  r.ku = r.kuDescribing;

  // Refinement: the cycle's harmonics shift its switching instants, so it does not sit
  // exactly at the -180 degree point. Both cycles give the plant's response exactly
  // (G = Y1 / U1 of the fundamentals); a second cycle with more hysteresis (which lags
  // and runs slower) gives a second point, and ln G, linear in ln w between the two,
  // gives the -180 degree crossing: T_u and K_u = 1 / |G| there.
  const Cycle c2 = runRelay(s, index, use.relay, set.hysteresis + 0.15 * c1.fundamental, set.maxTime, M);
  if (c2.steady && std::abs(c2.tu - c1.tu) > 1e-9 * c1.tu) {
    const double l1 = std::log(2 * kPi / c1.tu), l2 = std::log(2 * kPi / c2.tu);
    // Phases near -180 degrees, taken continuous through it.
    auto phase = [](std::complex<double> g) {
      double p = std::arg(g);
      if (p > 0) p -= 2 * kPi;
      return p;
    };
    const double p1 = phase(c1.g), p2 = phase(c2.g);
    if (p1 != p2) {
      const double t = (-kPi - p1) / (p2 - p1);
      const double lw = l1 + t * (l2 - l1);
      const double lm = std::log(std::abs(c1.g)) + t * (std::log(std::abs(c2.g)) - std::log(std::abs(c1.g)));
      if (std::abs(t) < 4.0) {
        r.refined = true;
        r.tu = 2 * kPi / std::exp(lw);
        r.ku = std::exp(-lm);
      }
    }
  }
  applyRule(set.rule, r.ku, r.tu, r.kp, r.ki, r.kd);

  // The linear prediction: the plant alone under a unit P gain (loop.h).
  try {
    LoopModel m = loopModel(s, index);
    m.kp = 1.0;
    m.ki = m.kd = 0.0;
    m.integral = false;
    const AxisAnalysis an = analyseAxis(m, 0.0);
    if (std::isfinite(an.m.gain_margin_db) && an.phase_crossover_hz > 0) {
      r.predictedKu = std::pow(10.0, an.m.gain_margin_db / 20.0);
      r.predictedTu = 1.0 / an.phase_crossover_hz;
    }
    LoopModel t = loopModel(s, index);
    t.kp = r.kp;
    t.ki = r.ki;
    t.kd = r.kd;
    t.integral = r.ki != 0.0;
    const AxisMargins tm = margins(t);
    r.hasTunedMargins = true;
    r.tunedPhaseMarginDeg = tm.phase_margin_deg;
    r.tunedGainMarginDb = tm.gain_margin_db;
    r.tunedStable = tm.stable;
  } catch (const InputError&) {
    // No linear model (e.g. friction only): the relay result stands alone.
  }
  return r;
}

Json autotuneJson(const RelayResult& r) {
  Json j;
  j["ku"] = r.ku;
  j["tu_s"] = r.tu;
  j["rule"] = r.rule;
  j["kp"] = r.kp;
  j["ki"] = r.ki;
  j["kd"] = r.kd;
  j["axis"] = r.axis;
  j["relay_auto"] = r.relayAuto;
  if (!r.relayNote.empty()) j["relay_note"] = r.relayNote;
  j["refined"] = r.refined;
  j["ku_describing_function"] = r.kuDescribing;
  j["tu_describing_function_s"] = r.tuDescribing;
  j["relay"] = r.relay;
  j["hysteresis_mm"] = r.hysteresis;
  j["amplitude_mm"] = r.amplitude;
  j["fundamental_mm"] = r.fundamental;
  j["periods"] = r.periods;
  j["elapsed_s"] = r.elapsed;
  if (r.predictedKu > 0) {
    j["predicted"] = {{"ku", r.predictedKu}, {"tu_s", r.predictedTu}};
  }
  if (r.hasTunedMargins) {
    auto num = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
    j["tuned"] = {{"phase_margin_deg", num(r.tunedPhaseMarginDeg)}, {"gain_margin_db", num(r.tunedGainMarginDb)},
                  {"stable", r.tunedStable}};
  }
  return j;
}

}  // namespace cl::freq
