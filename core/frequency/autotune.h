// Relay autotune as LinuxCNC's at_pid does it (Astrom-Hagglund relay feedback): the
// axis's controller is replaced by a relay of amplitude d with hysteresis h on the
// position error (reference held at 0),
//   u_k = +d if e_k > h,  -d if e_k < -h,  else u_{k-1}   (e = -measured position),
// on the simulator's full nonlinear axis (sim::AxisRuntime: friction, saturation,
// backlash, encoder). The loop settles into a limit cycle of period T_u and position
// amplitude a; the describing function of the relay gives the ultimate gain
//   K_u = 4 d / (pi a)
// (a = the fundamental's amplitude of the position, read by a DFT over whole periods;
// the peak amplitude is reported too). With h = 0 the cycle sits where the plant's
// phase is -180 degrees, i.e. at the phase crossover of the exact discrete loop of
// loop.h with a unit P gain: K_u = 10^{GM/20}, T_u = 1 / f_pc.
//
// Tuning rules on (K_u, T_u), in pid.h's form u = kp e + ki int e + kd e':
//   zn            Ziegler-Nichols:      kp = 0.6 K_u,   T_i = T_u / 2,   T_d = T_u / 8
//   tl            Tyreus-Luyben:        kp = K_u / 2.2, T_i = 2.2 T_u,   T_d = T_u / 6.3
//   no_overshoot  Ziegler-Nichols "no overshoot": kp = 0.2 K_u, T_i = T_u / 2, T_d = T_u / 3
// with ki = kp / T_i and kd = kp T_d.
//
// The run is bounded: at most maxTime seconds of axis time; an axis that does not
// oscillate (e.g. a relay below the breakaway friction) is an error, not a hang.
#pragma once

#include <string>

#include "sim/scenario.h"
#include "util/json_doc.h"

namespace cl::freq {

struct RelaySettings {
  double relay = 1.0;       // d, the plant's input units
  // Choose d from the axis instead (relay is then ignored): 500 times its breakaway
  // friction, so that friction biases K_u by about 2 % or less, at least 1, and at
  // most 80 % of its input saturation.
  bool autoRelay = false;
  double hysteresis = 0.0;  // h, mm
  std::string rule = "zn";  // zn | tl | no_overshoot
  double maxTime = 120.0;   // s of axis time (the work budget)
  int measurePeriods = 8;   // periods averaged once the cycle is steady
};

struct RelayResult {
  std::string axis, rule;
  double ku = 0, tu = 0;                   // ultimate gain (u/mm) and period (s), refined
  double kuDescribing = 0, tuDescribing = 0;  // at_pid's 4 d / (pi a) with the peak a, and the cycle's period
  bool refined = false;                    // ku, tu from the two-cycle refinement (else the describing function)
  double amplitude = 0;                    // peak position amplitude of the cycle, mm
  double fundamental = 0;                  // amplitude of its fundamental, mm
  double kp = 0, ki = 0, kd = 0;           // the rule's gains
  int periods = 0;                         // periods measured
  double elapsed = 0;                      // axis time until the cycle was steady, s
  // The linear prediction (loop.h, plant alone under a unit P gain): 0 if none.
  double predictedKu = 0, predictedTu = 0;
  // The tuned PID's margins on the linear model (loop.h), if there is one.
  bool hasTunedMargins = false;
  double tunedPhaseMarginDeg = 0, tunedGainMarginDb = 0;
  bool tunedStable = false;
  double relay = 0, hysteresis = 0;  // the settings used (relay after saturation)
  bool relayAuto = false;            // d was chosen by autoRelay
  std::string relayNote;             // how, and what limits it
};

// Tuning rules (throws std::invalid_argument for an unknown rule name).
void applyRule(const std::string& rule, double ku, double tu, double& kp, double& ki, double& kd);
bool knownRule(const std::string& rule);

// Throws InputError for an unknown axis name, d <= 0, h < 0, a hysteresis the relay
// cannot overcome, or an axis that does not oscillate within the budget. `where`
// names the place (the scenario file or an option) such errors are located at.
RelayResult relayAutotune(const Scenario& s, const std::string& axis, const RelaySettings& set,
                          const SourceLoc& where = {});

Json autotuneJson(const RelayResult& r);

}  // namespace cl::freq
