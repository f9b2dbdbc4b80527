// A scenario: everything one simulation run needs, as plain data. Read from and
// written to the scenario JSON of SPEC section 9 by core/io/scenario_io.h; edited
// by the GUI panels; run by core/sim/simulation.h.
#pragma once

#include <string>
#include <vector>

#include "analysis/machine_errors.h"
#include "util/param.h"
#include "util/json_doc.h"

namespace cl {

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

  double T() const { return sim.get("sampling_time_s"); }
  int iterations() const { return static_cast<int>(sim.get("iterations")); }
  int naxes() const { return static_cast<int>(axes.size()); }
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
