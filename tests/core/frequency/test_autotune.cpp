// Relay autotune (core/frequency/autotune.h) on the simulator's own axis: on a
// type-1 + P axis K_u and T_u agree with the phase crossover of the exact discrete
// loop (loop.h) within 2 % (the brief's bound), and the rules give their gains.
#include <gtest/gtest.h>

#include <cmath>

#include "frequency/autotune.h"
#include "frequency/loop.h"
#include "io/scenario_io.h"
#include "util/error.h"

using namespace cl;

namespace {

Scenario axisScenario(double T, const std::string& xPlant) {
  const std::string text = R"({"name": "a", "sampling_time_s": )" + std::to_string(T) + R"(,
    "path": {"type": "line", "from": [0, 0], "to": [10, 10]}, "feed": {"rate_mm_s": 20},
    "axes": {"x": {"plant": )" + xPlant + R"(, "controller": {"type": "p", "kp": 5}},
             "y": {"plant": {"type": "type1"}, "controller": {"type": "p", "kp": 5}}}})";
  return io::readScenarioText(text).scenario;
}

}  // namespace

TEST(RelayAutotune, Type1PMatchesThePhaseCrossoverOfTheExactLoop) {
  struct Case {
    double T;
    const char* plant;
  };
  for (const Case& c : {Case{1e-3, R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10})"},
                        Case{1e-3, R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10, "current_lag_s": 0.002})"},
                        Case{2.5e-4, R"({"type": "type1", "time_constant_s": 0.065, "gain_per_s": 11.5, "current_lag_s": 0.002})"}}) {
    const Scenario s = axisScenario(c.T, c.plant);
    // Independent of the relay: the loop of the plant under a unit P gain.
    freq::LoopModel m = freq::loopModel(s, 0);
    m.kp = 1.0;
    const freq::AxisAnalysis an = freq::analyseAxis(m, 0.0);
    const double ku = std::pow(10.0, an.m.gain_margin_db / 20.0), tu = 1.0 / an.phase_crossover_hz;
    const freq::RelayResult r = freq::relayAutotune(s, "x", freq::RelaySettings{});
    SCOPED_TRACE(c.plant);
    EXPECT_TRUE(r.refined);
    EXPECT_NEAR(r.ku / ku, 1.0, 0.02);
    EXPECT_NEAR(r.tu / tu, 1.0, 0.02);
    std::printf("T %g: K_u %.4g (exact %.4g, %.2f %%; describing function %.4g, %.1f %%), T_u %.5g s (exact %.5g, %.2f %%)\n",
                c.T, r.ku, ku, 100 * (r.ku / ku - 1), r.kuDescribing, 100 * (r.kuDescribing / ku - 1), r.tu, tu,
                100 * (r.tu / tu - 1));
    // The describing function's classic value (peak amplitude) is off by up to ~20 %.
    EXPECT_NEAR(r.kuDescribing / ku, 1.0, 0.25);
  }
}

TEST(RelayAutotune, RulesGiveTheirGains) {
  double kp, ki, kd;
  freq::applyRule("zn", 100, 0.05, kp, ki, kd);
  EXPECT_DOUBLE_EQ(kp, 60);
  EXPECT_DOUBLE_EQ(ki, 60 / 0.025);
  EXPECT_DOUBLE_EQ(kd, 60 * 0.05 / 8);
  freq::applyRule("tl", 100, 0.05, kp, ki, kd);
  EXPECT_DOUBLE_EQ(kp, 100 / 2.2);
  EXPECT_DOUBLE_EQ(ki, kp / (2.2 * 0.05));
  EXPECT_DOUBLE_EQ(kd, kp * 0.05 / 6.3);
  freq::applyRule("no_overshoot", 100, 0.05, kp, ki, kd);
  EXPECT_DOUBLE_EQ(kp, 20);
  EXPECT_DOUBLE_EQ(ki, 20 / 0.025);
  EXPECT_DOUBLE_EQ(kd, 20 * 0.05 / 3);
  EXPECT_FALSE(freq::knownRule("pessen"));
}

TEST(RelayAutotune, HysteresisSlowsTheCycle) {
  // A hysteresis h lags the relay by asin(h / a): the cycle moves to lower frequency.
  const Scenario s = axisScenario(1e-3, R"({"type": "type1", "time_constant_s": 0.045, "gain_per_s": 10, "current_lag_s": 0.002})");
  freq::RelaySettings set;
  const freq::RelayResult a = freq::relayAutotune(s, "x", set);
  set.hysteresis = 0.5 * a.fundamental;
  const freq::RelayResult b = freq::relayAutotune(s, "x", set);
  EXPECT_GT(b.tuDescribing, a.tuDescribing * 1.05);
}

TEST(RelayAutotune, BadInputAndTheWorkBudget) {
  const Scenario s = axisScenario(1e-3, R"({"type": "mass_friction", "mass_kg": 0.65, "viscous": 0.01, "coulomb_n": 4, "static_n": 1.5})");
  freq::RelaySettings set;
  EXPECT_THROW(freq::relayAutotune(s, "q", set), InputError);
  set.relay = 0;
  EXPECT_THROW(freq::relayAutotune(s, "x", set), InputError);
  set.relay = 2;  // below the 5.5 N breakaway: the axis never moves
  set.maxTime = 2e3;
  try {
    freq::relayAutotune(s, "x", set, SourceLoc{"s.json", 3, 4});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 3);
    EXPECT_NE(e.message().find("does not oscillate"), std::string::npos) << e.message();
  }
}

TEST(RelayAutotune, AutomaticRelayKeepsFrictionFromBiasingTheUltimateGain) {
  // The default machine's x axis has Coulomb friction 0.2 (input units). A relay of
  // 1 spends a fifth of itself on friction and reads K_u about five times too high;
  // the automatic relay (500 x breakaway = 100) lands within the brief's 2 % (+ the
  // half percent by which friction still lowers the cycle's amplitude).
  const Scenario s = io::readScenarioFile(std::string(CONTOURLAB_SOURCE_DIR) + "/resources/scenarios/default.json").scenario;
  freq::LoopModel m = freq::loopModel(s, 0);
  EXPECT_DOUBLE_EQ(m.breakaway, 0.2);
  m.kp = 1.0;
  m.ki = m.kd = 0.0;
  m.integral = false;
  const freq::AxisAnalysis an = freq::analyseAxis(m, 0.0);
  const double ku = std::pow(10.0, an.m.gain_margin_db / 20.0);
  freq::RelaySettings fixed;  // relay 1
  const freq::RelayResult small = freq::relayAutotune(s, "x", fixed);
  EXPECT_GT(small.ku / ku, 2.0) << "friction no longer biases a small relay: is the plant still frictional?";
  freq::RelaySettings a;
  a.autoRelay = true;
  const freq::RelayResult r = freq::relayAutotune(s, "x", a);
  EXPECT_TRUE(r.relayAuto);
  EXPECT_DOUBLE_EQ(r.relay, 100.0);
  EXPECT_NEAR(r.ku / ku, 1.0, 0.025);
  EXPECT_NEAR(r.tu * an.phase_crossover_hz, 1.0, 0.02);
  EXPECT_NE(r.relayNote.find("500 x the breakaway friction 0.2"), std::string::npos) << r.relayNote;
}

TEST(RelayAutotune, AutomaticRelayStaysBelowTheSaturation) {
  // 500 x (static 5.5 N) would be 2750 N; the mass-friction axis saturates at 100 N.
  const Scenario s = axisScenario(1e-3, R"({"type": "mass_friction", "mass_kg": 0.65, "viscous": 0.05,
      "coulomb_n": 4, "static_n": 5.5, "saturation": 100})");
  freq::RelaySettings a;
  a.autoRelay = true;
  const freq::RelayResult r = freq::relayAutotune(s, "x", a);
  EXPECT_DOUBLE_EQ(r.relay, 80.0);
  EXPECT_NE(r.relayNote.find("limited to 80 % of the saturation 100"), std::string::npos) << r.relayNote;
  EXPECT_NE(r.relayNote.find("K_u reads high"), std::string::npos) << r.relayNote;
}
