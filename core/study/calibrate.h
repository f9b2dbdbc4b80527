// Calibration of one hidden parameter against published numbers (issue 12 item 6):
// the papers print their results but not every parameter of the simulation behind
// them. Given the runs a table comes from and the table's numbers, find the value of
// one scalar parameter that makes our runs reproduce the table, by least squares on
// the log ratios ours / paper (so that numbers spanning decades weigh alike), with
// a coarse log grid to find the basin and Brent's method (Boost.Math) within it.
// docs/reproduction.md ("Calibrating seed 001's drive gain") uses it on seed 001.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "geometry/curve.h"
#include "sim/scenario.h"

namespace cl::study {

// One run and the published numbers it is compared with.
struct CalibrationCase {
  std::string label;
  Scenario scenario;  // as read (the parameter is applied to a copy)
  std::shared_ptr<const geo::Curve> path;
  std::vector<std::pair<std::string, double>> targets;  // metrics.json key -> paper's value (> 0)
};

struct CalibrationSpec {
  std::vector<CalibrationCase> cases;
  // Writes the parameter value x into a copy of a case's scenario.
  std::function<void(Scenario&, double)> apply;
  double lo = 0.1, hi = 10.0;  // bounds of x (> 0; searched on a log scale)
  int gridPoints = 17;         // coarse scan of [lo, hi] before Brent
  int bits = 30;               // Brent's precision in bits of log x
};

struct CalibrationResult {
  double value = 0.0;    // the fitted x
  double cost = 0.0;     // sum of squared log ratios at x
  double logStdError = 0.0;  // standard error of ln x from the residuals' slope (1 parameter)
  int evaluations = 0;   // cost evaluations (each runs every case)
  // At x: per case, per target, ours (NaN when the run diverged or lacks the key).
  std::vector<std::vector<double>> ours;
};

// Multiplies the named plant parameter of every axis by x (e.g. "gain_per_s": one
// drive gain shared by all axes, their ratios kept as the paper prints them).
std::function<void(Scenario&, double)> scaleAxisPlants(std::string key);

// Runs every case with the parameter at x; ours[case][target].
std::vector<std::vector<double>> evaluateCalibration(const CalibrationSpec& spec, double x);

// Sum over all targets of ln(ours / paper)^2; a diverged run or a missing or
// non-positive number counts as 1e6 per target.
double calibrationCost(const CalibrationSpec& spec, const std::vector<std::vector<double>>& ours);

// The fit. Throws InputError when the spec is empty or its bounds are not 0 < lo < hi.
CalibrationResult calibrate(const CalibrationSpec& spec);

}  // namespace cl::study
