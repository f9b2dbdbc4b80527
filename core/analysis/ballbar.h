// Circular test (ballbar) analysis of one or two directions (issue 14, SPEC section
// 10): the ISO 230-4 figures of each direction and of both, and a diagnosis of the
// machine from the radial deviation dr(theta) of both directions. Every figure and
// every method is defined in docs/ballbar.md with its formula.
//
// Coordinates are those of the test plane: (p, q) along its first and second axis
// (x, y for XY; y, z for YZ; z, x for ZX), angles counter-clockwise from the first
// axis about the nominal centre.
#pragma once

#include <string>
#include <vector>

#include "analysis/circle_fit.h"
#include "analysis/min_zone.h"

namespace cl::analysis {

struct BallbarRunInput {
  int direction = 1;  // +1 counter-clockwise, -1 clockwise
  const double* p = nullptr;  // actual positions along the plane's first axis, mm
  const double* q = nullptr;  // and its second axis
  std::size_t n = 0;
};

struct BallbarRunFigures {
  int direction = 1;
  BallbarData data;          // angle and dr of every sample, G, F_max, F_min, LSQ circle
  MinZoneCircle minZone;     // exact minimum-zone circle of this direction
  double coverageDeg = 0;    // angle swept by the samples
};

struct Diagnosis {
  std::string key;    // as in ballbar.json "diagnostics", e.g. "backlash_x_um"
  std::string label;  // "Backlash X"
  double value = 0;   // in `unit`
  std::string unit;   // "um", "ms", "um/m", "ppm", "mm"
  double pvUm = 0;    // peak-to-valley of its share of dr, um (what it adds to G)
  double shareOfG = 0;  // pvUm / G(b), 0..; 0 where the term does not enter G
};

struct BallbarFit {
  double residualRmsUm = 0;  // dr minus every fitted term, both directions
  double residualPvUm = 0;
  bool poor = false;         // residual large against G(b): the diagnosis is not reliable
  std::string note;          // why, when poor
};

struct BallbarSettings {
  double feed = 0;           // programmed feed, mm/s (servo mismatch = 2 A / v)
  std::string axes[2] = {"x", "y"};  // names of the plane's axes, for the keys
  double spikeWindowDeg = 0;  // window after each reversal; 0 = max(2 deg, 0.2 s of travel)
  double minCyclicPeriodMm = 0;  // shortest cyclic period searched; 0 = 8 sample spacings
  double maxCyclicPeriodMm = 0;  // longest; 0 = R / 4
};

struct BallbarReport {
  Circle2 nominal;
  std::vector<BallbarRunFigures> runs;
  Circle2 lsqBoth;      // least-squares circle of both directions together
  double Gb = 0;        // bidirectional circular deviation G(b), mm
  double H = 0;         // circular hysteresis, mm (0 with one direction)
  std::vector<Diagnosis> diagnostics;  // in a fixed order; ranked() sorts by share
  BallbarFit fit;
  const Diagnosis* find(const std::string& key) const;
  std::vector<const Diagnosis*> ranked() const;
};

// Throws std::invalid_argument for an empty run or a nominal radius <= 0 (callers
// that read files check these with located errors first).
BallbarReport analyseBallbar(const Circle2& nominal, const std::vector<BallbarRunInput>& runs,
                             const BallbarSettings& settings);

// Angle swept by the points about the centre (unwrapped, absolute), degrees.
double sweptAngleDeg(const Circle2& c, const double* p, const double* q, std::size_t n);

}  // namespace cl::analysis
