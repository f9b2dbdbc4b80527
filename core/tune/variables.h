// A tuning variable's place in a scenario: a dotted scenario key
// ("axes.x.controller.kp", "contour.controller.gain", "feed.rate_mm_s") resolved
// once against a scenario to the parameter block that holds it and the description
// of that parameter, so that an evaluation sets the value directly in the
// scenario's ParamValues (no JSON is read again per evaluation).
#pragma once

#include <string>

#include "sim/scenario.h"
#include "util/param.h"

namespace cl::tune {

struct ParamTarget {
  enum class Block { Sim, Feed, Disturbance, AxisPlant, AxisController, AxisImperfections, ContourController, EstimatorParams };
  Block block = Block::Sim;
  int axis = -1;              // index into Scenario::axes for the axis blocks
  std::string param;          // the key inside the block ("kp")
  const ParamDesc* desc = nullptr;  // its description (range, kind, log scale)
};

// Resolves `dotted` against `s` (as read from its file, `written` its JSON): the
// block must exist in the scenario JSON (for the model blocks) and the last key must
// be a Real or Integer parameter of the model there. Throws InputError without a
// place; the message says what is wrong ("axes.x.controller.ki: the 'p' controller
// has no parameter 'ki' (its numeric parameters: kp, velocity_ff, accel_ff)").
ParamTarget resolveTarget(const Scenario& s, const Json& written, const std::string& dotted);

ParamValues& targetValues(Scenario& s, const ParamTarget& t);
const ParamValues& targetValues(const Scenario& s, const ParamTarget& t);

// The value the scenario runs with (its description's default when not written;
// NaN for an absent optional parameter).
double currentValue(const Scenario& s, const ParamTarget& t);
// Sets the value (an Integer parameter is rounded to the nearest integer).
void setValue(Scenario& s, const ParamTarget& t, double v);

}  // namespace cl::tune
