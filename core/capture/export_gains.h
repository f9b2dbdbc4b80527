// Our axis controllers as LinuxCNC's HAL `pid` component sees them (SPEC section
// 10, docs/captures.md). LinuxCNC's pid computes, every servo period,
//   output = bias + P e + I sum(e dt) + D de/dt + FF0 cmd + FF1 dcmd/dt + FF2 d2cmd/dt2
// (e = command - feedback, dead band on e, |output| <= MAX_OUTPUT when nonzero).
// Our PID (core/control/pid.cpp) gives u = kp e + ki sum(e T) + kd de/dt
// + velocity_ff g_v v_ref + accel_ff g_a a_ref with the same backward difference
// and rectangle integral, so the terms map one to one; only the output unit differs:
//   output "drive":    HAL output in our drive-input units u (gains as they are);
//   output "velocity": HAL output a velocity command in machine units/s, for a drive
//                      in velocity mode: a type-1 drive turns u into the velocity K u,
//                      so every gain is multiplied by K.
// Machine units mm or inch change the gains that carry a length unit.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario.h"
#include "util/json_doc.h"

namespace cl::capture {

struct HalPid {
  double P = 0, I = 0, D = 0, FF0 = 0, FF1 = 0, FF2 = 0, deadband = 0, maxOutput = 0, bias = 0;
  double maxErrorI = 0;       // pid.N.maxerrorI (0 = no limit)
  std::string output;         // "velocity" or "drive"
  std::string outputUnit;     // "mm/s", "in/s", "u"
  std::vector<std::string> notes;  // the conversion, one line each (printed as comments)
};

// Throws InputError for an axis controller LinuxCNC's pid cannot express, or an
// output mode the plant does not support. `output` empty: "velocity" for type1
// plants, else "drive". `units`: "mm" or "inch".
HalPid halPid(const AxisSpec& axis, double T, const std::string& output, const std::string& units);

// The [JOINT_n] INI section with comments stating the conversion.
std::string linuxcncIni(const Scenario& s, int axis, const HalPid& p, const std::string& units);

// Every gain of the scenario: axis controllers (ours and their LinuxCNC form) and
// the contour controller.
Json gainsJson(const Scenario& s);

}  // namespace cl::capture
