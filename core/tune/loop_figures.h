// The per-axis loop figures the optimiser's constraints need: phase margin, gain
// margin and velocity gain K_v. Kept behind this one function so that the exact
// discrete-loop analysis of core/frequency replaces the fallback in one place.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario.h"

namespace cl::tune {

struct AxisFigures {
  std::string axis;
  bool hasMargins = false;  // phase and gain margin known
  double phaseMarginDeg = 0, gainMarginDb = 0;
  bool hasKv = false;       // a finite velocity gain (type-1 loop without integrator)
  double kvPerS = 0;
};

// Whether this build can compute margins (the frequency area is linked in).
bool marginsAvailable();

// One entry per axis of `s`, in order. Axes whose loop is not linear enough to
// analyse leave the flags false (the constraint reports them as violated).
std::vector<AxisFigures> axisFigures(const Scenario& s);

}  // namespace cl::tune
