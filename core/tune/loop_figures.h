// The per-axis loop figures the optimiser's constraints need: phase margin, gain
// margin and velocity gain K_v, from the exact discrete-loop analysis of
// core/frequency (cl::freq::axisMargins). Kept behind this one function so the
// evaluator does not depend on how they are computed.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario.h"

namespace cl::tune {

struct AxisFigures {
  std::string axis;
  bool hasMargins = false;  // the axis has a linear model (margins and K_v known)
  bool stable = false;      // its closed loop is stable
  double phaseMarginDeg = 0, gainMarginDb = 0;
  bool hasKv = false;       // a finite velocity gain (no integrator in the loop)
  double kvPerS = 0;
};

// Whether this build can compute margins.
bool marginsAvailable();

// One entry per axis of `s`, in order. An axis without a linear model (the frequency
// area names it) leaves the flags false, and the constraints count it as violated.
std::vector<AxisFigures> axisFigures(const Scenario& s);
AxisFigures axisFigures(const Scenario& s, int axis);

// The figures of the axes last asked for, recomputed only for an axis whose plant,
// controller or sampling time changed (an optimiser moves one gain at a time, and
// the exact analysis costs more than a short run). One cache per worker.
class FiguresCache {
 public:
  std::vector<AxisFigures> get(const Scenario& s);

 private:
  struct Entry {
    bool valid = false;
    double T = 0;
    ModelConfig plant, controller;
    AxisFigures figures;
  };
  std::vector<Entry> entries_;
};

}  // namespace cl::tune
