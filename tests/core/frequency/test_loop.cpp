// The exact discrete loop analysis (core/frequency/loop.h) against closed forms:
// type-1 + P, L(s) = K kp / (s (tau s + 1)), whose continuous margins are known in
// closed form and whose ZOH discretisation is
//   G(z) = K [(T - tau (1 - a)) z + (tau (1 - a) - a T)] / ((z - 1)(z - a)),  a = e^{-T/tau},
// computed here independently of the library (no matrix exponential), and against the
// simulator's own classes closing the loop sample by sample.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "frequency/loop.h"
#include "io/scenario_io.h"
#include "sim/axis_runtime.h"
#include "util/error.h"

using namespace cl;
using cplx = std::complex<double>;

namespace {

constexpr double kPi = std::numbers::pi;

std::string scenarioText(const std::string& xPlant, const std::string& xCtrl, double T = 1e-3,
                         const std::string& extra = "") {
  return std::string(R"({"name": "freq", "sampling_time_s": )") + std::to_string(T) +
         R"(, "path": {"type": "circle", "center": [0, 0], "radius": 10, "start_deg": 0, "ccw": true, "turns": 1},
  "feed": {"rate_mm_s": 62, "profile": "constant"},
  "axes": {"x": {"plant": )" + xPlant + R"(, "controller": )" + xCtrl + R"(},
           "y": {"plant": {"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5},
                 "controller": {"type": "p", "kp": 5}}})" + extra + "}";
}

Scenario type1P(double tau, double K, double kp, double T) {
  const std::string plant = R"({"type": "type1", "time_constant_s": )" + std::to_string(tau) +
                            R"(, "gain_per_s": )" + std::to_string(K) + "}";
  const std::string ctrl = R"({"type": "p", "kp": )" + std::to_string(kp) + "}";
  return io::readScenarioText(scenarioText(plant, ctrl, T)).scenario;
}

// The independent discrete model of type-1 + P.
struct ZohType1P {
  double tau, K, kp, T;
  cplx L(double w) const {
    const double a = std::exp(-T / tau);
    const cplx z = std::polar(1.0, w * T);
    return kp * K * ((T - tau * (1 - a)) * z + (tau * (1 - a) - a * T)) / ((z - 1.0) * (z - a));
  }
};

// Plain bisection on a sign change of f over [a, b].
template <class F>
double bisect(F f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm > 0) == (fa > 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

TEST(FrequencyLoop, Type1PContinuousMarginsInClosedForm) {
  // T = 10 us: the ZOH's phase lag w_c T / 2 is 0.01 degree, below the tolerance.
  const double tau = 0.045, K = 10.0, kp = 5.0, T = 1e-5;
  const Scenario s = type1P(tau, K, kp, T);
  const freq::LoopModel m = freq::loopModel(s, 0);
  const freq::AxisMargins g = freq::margins(m);
  const double Kv = K * kp;
  // |L(jw)| = 1: Kv = w sqrt(1 + tau^2 w^2)  =>  w^2 = (sqrt(1 + 4 tau^2 Kv^2) - 1) / (2 tau^2).
  const double wc = std::sqrt((std::sqrt(1 + 4 * tau * tau * Kv * Kv) - 1) / (2 * tau * tau));
  const double pm = 90.0 - std::atan(tau * wc) * 180.0 / kPi;
  EXPECT_NEAR(g.crossover_hz, wc / (2 * kPi), 1e-3 * wc / (2 * kPi));
  EXPECT_NEAR(g.phase_margin_deg, pm, 0.1);
  EXPECT_NEAR(g.kv_per_s, Kv, 1e-6 * Kv);  // seed 001 eq 2: K_v = kp K
  EXPECT_TRUE(g.stable);
  // Continuous: no phase crossover; the discrete loop has one near Nyquist, far down.
  EXPECT_GT(g.gain_margin_db, 40.0);
}

TEST(FrequencyLoop, Type1PDiscreteMarginsMatchTheIndependentZohModel) {
  for (double kp : {2.0, 5.0, 20.0, 60.0}) {
    for (double T : {1e-3, 4e-3}) {
      const double tau = 0.045, K = 10.0;
      const Scenario s = type1P(tau, K, kp, T);
      const freq::AxisMargins g = freq::margins(freq::loopModel(s, 0));
      const ZohType1P ref{tau, K, kp, T};
      // Gain crossover: |L| = 1 on (0, pi/T); |L| decreases monotonically here.
      const double wn = kPi / T;
      const double wc = bisect([&](double w) { return std::abs(ref.L(w)) - 1.0; }, 1e-6, wn);
      double pm = 180.0 + std::arg(ref.L(wc)) * 180.0 / kPi;
      if (pm > 180.0) pm -= 360.0;
      // Phase crossover: arg L = -180 deg, i.e. Im L changes sign once below Nyquist.
      const double wp = bisect([&](double w) { return ref.L(w).imag(); }, 1e-6, wn * (1 - 1e-9));
      const double gm = -20.0 * std::log10(std::abs(ref.L(wp)));
      SCOPED_TRACE("kp " + std::to_string(kp) + " T " + std::to_string(T));
      EXPECT_NEAR(g.phase_margin_deg, pm, 0.1);
      EXPECT_NEAR(g.gain_margin_db, gm, 0.01);
      EXPECT_NEAR(g.crossover_hz, wc / (2 * kPi), 1e-6 * wc);
      // Stability agrees with the sign of the gain margin (Nyquist, one integrator).
      EXPECT_EQ(g.stable, gm > 0);
      // Discrete PM is below the continuous one by about the ZOH's w_c T / 2.
      const double wcc = std::sqrt((std::sqrt(1 + 4 * tau * tau * K * K * kp * kp) - 1) / (2 * tau * tau));
      const double pmc = 90.0 - std::atan(tau * wcc) * 180.0 / kPi;
      EXPECT_LT(g.phase_margin_deg, pmc);
      if (wc * T < 0.2) {
        EXPECT_NEAR(pmc - g.phase_margin_deg, wc * T / 2 * 180.0 / kPi, 0.1);
      }
    }
  }
}

TEST(FrequencyLoop, HighGainIsUnstableWithNegativeGainMargin) {
  // Critical gain of the discrete type-1 + P loop: kp where GM = 0.
  const Scenario s = type1P(0.045, 10.0, 250.0, 1e-3);
  const freq::AxisMargins g = freq::margins(freq::loopModel(s, 0));
  EXPECT_FALSE(g.stable);
  EXPECT_LT(g.gain_margin_db, 0.0);
  EXPECT_LT(g.phase_margin_deg, 0.0);
}

TEST(FrequencyLoop, ControllerIsThePidDifferenceEquation) {
  // Feed the simulator's own PID an impulse and compare the DFT of its response with
  // C(e^{jwT}) (the filtered derivative decays as a^k, the integral stays: take the
  // response to a step and divide by the step's transform z/(z-1)).
  const std::string ctrl = R"({"type": "pid", "kp": 4, "ki": 30, "kd": 0.08, "derivative_filter_s": 0.004})";
  const Scenario s = io::readScenarioText(
      scenarioText(R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10})", ctrl)).scenario;
  const freq::LoopModel m = freq::loopModel(s, 0);
  sim::AxisRuntime ax(s.axes[0], s.T());
  ax.reset(0.0);
  // Impulse response h_k of C. The first sample only primes e_{k-1} (pid.h: D_0 = 0,
  // no kick), so the impulse comes at k = 1 after one zero sample.
  const int n = 4000;
  std::vector<double> h(n);
  ax.control(AxisControlInput{0.0, 0, 0});
  for (int k = 0; k < n; ++k) h[k] = ax.control(AxisControlInput{k == 0 ? 1.0 : 0.0, 0, 0});
  for (double w : {3.0, 40.0, 400.0, 2500.0}) {
    // h = (kp + D part) impulse + ki T (a step): sum h_k z^-k converges for the decaying
    // part; the step part is ki T z / (z - 1) exactly.
    const cplx z = std::polar(1.0, w * s.T());
    cplx sum = 0;
    const double kiT = 30 * s.T();
    for (int k = 0; k < n; ++k) sum += (h[k] - kiT) * std::pow(z, -k);
    sum += kiT * z / (z - 1.0);
    const cplx C = m.controller(w);
    EXPECT_NEAR(std::abs(sum - C) / std::abs(C), 0.0, 1e-9) << "w " << w;
  }
}

TEST(FrequencyLoop, ClosedLoopMatchesTheSimulatorsOwnLoop) {
  // Type-1 with current lag under PID with derivative filter: drive the reference with
  // a sine, close the loop with sim::AxisRuntime exactly as ControlStep does (u_k from
  // the position at kT, held over the period), and read the amplitude and phase of the
  // response by a DFT over whole periods after the transient.
  const std::string plant = R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10, "current_lag_s": 0.003})";
  const std::string ctrl = R"({"type": "pid", "kp": 5, "ki": 8, "kd": 0.1, "derivative_filter_s": 0.002})";
  const Scenario s = io::readScenarioText(scenarioText(plant, ctrl)).scenario;
  const freq::LoopModel m = freq::loopModel(s, 0);
  ASSERT_TRUE(freq::margins(m).stable);
  const double T = s.T();
  for (int periodSamples : {1000, 125, 20}) {
    const double w = 2 * kPi / (periodSamples * T);
    sim::AxisRuntime ax(s.axes[0], T);
    ax.reset(0.0);
    const int settle = 20000, periods = 4;
    cplx acc = 0;
    for (int k = 0; k < settle + periods * periodSamples; ++k) {
      const double r = std::sin(w * k * T);
      const double y = ax.measured();
      if (k >= settle) acc += y * std::polar(1.0, -w * k * T);
      const double u = ax.control(AxisControlInput{r - y, 0, 0});
      ax.step(u, 0.0);
    }
    // y = Im(T e^{jwkT}) => DFT over whole periods gives N T / (2j).
    const cplx Tm = acc / (periods * periodSamples * 0.5) * cplx(0, 1);
    const cplx Te = m.closed(w);
    EXPECT_NEAR(std::abs(Tm - Te) / std::abs(Te), 0.0, 1e-6) << "period " << periodSamples;
  }
}

TEST(FrequencyLoop, MassFrictionAndSecondOrderAreAnalysed) {
  const std::string ctrl = R"({"type": "pid", "kp": 5, "ki": 20, "kd": 0.01})";
  const Scenario a = io::readScenarioText(scenarioText(
      R"({"type": "mass_friction", "mass_kg": 0.45, "viscous": 0.01, "coulomb_n": 3, "static_n": 1, "stribeck": 2})",
      ctrl)).scenario;
  const freq::AxisMargins g = freq::margins(freq::loopModel(a, 0));
  EXPECT_TRUE(std::isinf(g.kv_per_s));  // integral action: type 2
  EXPECT_NE(g.notes.find("friction linearised"), std::string::npos);
  const Scenario b = io::readScenarioText(
      scenarioText(R"({"type": "second_order"})", R"({"type": "pd", "kp": 5, "kd": 0.05})")).scenario;
  const freq::LoopModel mb = freq::loopModel(b, 0);
  const freq::AxisMargins gb = freq::margins(mb);
  // Second order x'' = g u - beta x': K_v = kp g / beta.
  const double gain = 5.0 * 2.5 / (2 * kPi * 1e-3), beta = 0.14 / 1e-3;
  EXPECT_NEAR(gb.kv_per_s, 5.0 * gain / beta, 1e-6 * gb.kv_per_s);
}

TEST(FrequencyLoop, FollowingErrorIsFeedOverKv) {
  // Seed 001 eq 2: steady following error f / K_v; full velocity feed-forward removes it.
  const Scenario s = type1P(0.045, 10.0, 5.0, 1e-3);
  const freq::FrequencyReport r = freq::analyseScenario(s);
  EXPECT_NEAR(r.axes[0].following_error_mm, 62.0 / 50.0, 1e-6);
  EXPECT_NEAR(r.axes[1].following_error_mm, 62.0 / 57.5, 1e-6);
  // Seed 001 eq 1 on a 45-degree line: eps = (f/2)(1/Kx - 1/Ky).
  EXPECT_NEAR(r.line45_contour_error_mm, 31.0 * (1 / 50.0 - 1 / 57.5), 1e-7);
  const Scenario ff = io::readScenarioText(scenarioText(
      R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10})",
      R"({"type": "p", "kp": 5, "velocity_ff": 1})")).scenario;
  EXPECT_NEAR(freq::analyseScenario(ff).axes[0].following_error_mm, 0.0, 1e-9);
}

TEST(FrequencyLoop, CircleOfIdenticalAxesShrinksByTheClosedLoopGain) {
  // Equal axes: the tool runs on a circle of radius R |T(e^{jwT})|, w = f / R (seed 001 eq 8).
  const std::string p = R"({"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5})";
  const Scenario s = io::readScenarioText(scenarioText(p, R"({"type": "p", "kp": 5})")).scenario;
  const freq::FrequencyReport r = freq::analyseScenario(s);
  const double w = 62.0 / 10.0;
  const double expect = 10.0 * std::abs(r.loops[1].closed(w));
  EXPECT_NEAR(r.circle_r_max_mm, expect, 1e-9);
  EXPECT_NEAR(r.circle_r_min_mm, expect, 1e-9);
  EXPECT_NEAR(r.kv_mismatch, 0.0, 1e-9);
}

TEST(FrequencyLoop, MassFrictionWithoutViscousHasNoLinearModel) {
  const std::string text = scenarioText(
      R"({"type": "mass_friction", "mass_kg": 0.45, "viscous": 0, "coulomb_n": 3})", R"({"type": "p", "kp": 5})");
  const Scenario s = io::readScenarioText(text).scenario;
  try {
    freq::axisMargins(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("axes.x.plant"), std::string::npos) << e.message();
  }
  auto doc = JsonDoc::parse(text, "s.json");
  const JsonNode axes = doc->root().at("axes");
  try {
    freq::axisMargins(s, &axes);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 3) << e.formatted();
    EXPECT_GT(e.loc().col, 1);
  }
}
