// A scenario: everything one simulation run needs, as plain data. Read from and
// written to the scenario JSON of SPEC section 9 by core/io/scenario_io.h; edited
// by the GUI panels; run by core/sim/simulation.h.
#pragma once

#include <string>
#include <vector>

#include "analysis/machine_errors.h"
#include "motion/interpolator.h"
#include "util/param.h"
#include "util/json_doc.h"

namespace cl {

// The scenario's own blocks as typed structs, bound to simulationDesc(), feedDesc()
// and disturbanceDesc() (the keys, defaults and ranges are written there only).
struct SimParams {
  double samplingTime = 0;     // sampling_time_s
  int iterations = 0;          // iterations
  double settleTime = 0;       // settle_time_s
  double divergenceLimit = 0;  // divergence_limit_mm
};
struct FeedParams {
  double rate = 0;  // rate_mm_s
  motion::Profile profile = motion::Profile::Constant;
  double accel = 0, jerk = 0;  // accel_mm_s2, jerk_mm_s3
  motion::StepMode interpolation = motion::StepMode::ArcLength;
  double chordTolerance = 0;  // chord_tolerance_mm
  double cornerStopDeg = 0;   // corner_stop_deg
  double rapid = 0;           // rapid_mm_s
};
struct DisturbanceParams {
  double force = 0;     // cutting_force_n
  double kc = 0;        // kc
  double exponent = 0;  // exponent
  double angleDeg = 0;  // angle_deg
  double start = 0;     // start_s
  double inputGain = 0; // input_gain
};

struct AxisSpec {
  std::string name;        // "x", "y" or "z"
  ModelConfig plant;       // plantTable()
  ModelConfig controller;  // axisControllerTable()
  ParamValues imperfections;  // imperfectionsDesc() (core/plant): backlash, encoder resolution, noise
};

struct Scenario {
  std::string name;
  std::string description;
  ParamValues sim;   // simulationDesc(): sampling_time_s, iterations, settle_time_s, ...
  Json path;         // the "path" object as written (validated by the path builder)
  std::string baseDir;   // folder that relative file names in `path` are resolved against
  ParamValues feed;  // feedDesc(): rate_mm_s, profile, accel_mm_s2, jerk_mm_s3, interpolation ...
  std::vector<AxisSpec> axes;  // 2 (x, y) or 3 (x, y, z), in that order
  std::string estimator = "none";  // contour.estimator: the model the controller uses
  ParamValues estimatorParams;     // contour.estimator_params
  ModelConfig contourController{"none", {}};  // contour.controller
  std::vector<std::string> compareEstimators;
  ParamValues disturbance;  // disturbanceDesc(): cutting force of seed 001 eqs 3-5
  Json cutting;             // disturbance.cutting (end-mill model, issue 5), null if none
  analysis::MachineErrors machine;  // "machine": geometric errors after the loop (docs/ballbar.md)
  // The paper's numbers, printed beside ours: {"source": "...", "note": "...",
  // "values": {"contour_error.peak_mm": 0.0037, ...}} with keys that are dotted
  // paths into metrics.json. Null if none.
  Json paper;

  double T() const { return simParams().samplingTime; }
  int iterations() const { return simParams().iterations; }
  int naxes() const { return static_cast<int>(axes.size()); }
  // The blocks as typed structs (absent keys take their defaults).
  SimParams simParams() const;
  FeedParams feedParams() const;
  DisturbanceParams disturbanceParams() const;
};

// Parameter descriptions of the scenario's own blocks (the model blocks use the
// tables of their families).
const ModelDesc& simulationDesc();
const ModelDesc& feedDesc();
const ModelDesc& disturbanceDesc();

// Every path type with its keys: the geometric types of core/geometry and the file
// types (gcode, dxf, csv) as the readers in core/gcode describe them. For docs and
// the GUI's path panel.
std::vector<const ModelDesc*> pathTypeDescs();

}  // namespace cl
