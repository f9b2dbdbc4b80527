// Identification of each axis's plant from a capture (SPEC section 10): nonlinear
// least squares (Eigen's Levenberg-Marquardt, unsupported/NonLinearOptimization)
// on the actual position. Open loop when the capture has the drive input u (the
// plant is driven by the recorded u); closed loop otherwise, through the capture's
// axis controller (the plant and that controller simulated on the commanded
// positions). Families and the parameters fitted, with the scenario's plant keys:
//   type1          time_constant_s, gain_per_s          (tau v' + v = K u)
//   second_order   inertia_kg_m2, damping_nm_s          (torque constant and pitch
//                  kept: only J and B are identifiable from x)
//   mass_friction  mass_kg, viscous, coulomb_n, static_n, stribeck (seed 000 eq 19)
// Optional dead time: whole samples of input delay, chosen by the best fit.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "capture/capture_file.h"

namespace cl::capture {

struct IdentifyOptions {
  std::string family = "type1";  // type1 | second_order | mass_friction
  int maxDeadTimeSamples = 0;    // 0 = no dead time; else try 0..this many samples
  int maxEvaluations = 4000;     // per axis and dead time
  // Cooperative cancellation (the GUI's Cancel): checked at every residual
  // evaluation (one simulation of the axis); identify() then throws Cancelled.
  const std::atomic<bool>* cancel = nullptr;
  // Progress in [0, 1] over all axes, called from the fitting thread at most
  // every few evaluations.
  std::function<void(double)> progress;
};

struct AxisFit {
  std::string axis;  // "x", "y", "z"
  std::vector<std::string> keys;
  std::vector<double> params, stdErr;  // stdErr: NaN where not determined
  double nrmse = 0.0;      // rms(residual) / rms(what the model must explain), see docs
  double rmsResidualMm = 0.0;
  bool openLoop = false;
  bool converged = false;
  int evaluations = 0;
  int deadTimeSamples = 0;
  double deadTimeS = 0.0;
  std::string status;   // the solver's stop reason
  ModelConfig plant;    // the fitted plant, runnable
};

struct Identification {
  std::vector<AxisFit> axes;
  bool converged() const;
  static constexpr double kPoorNrmse = 0.1;  // above this the model family does not explain the data
};

// Throws InputError for an unknown family or a capture that cannot be identified.
Identification identify(const LoadedCapture& c, const IdentifyOptions& opt);

// DIR/fit.json: {"axes": {"x": {"params", "std_err", "nrmse", ...}}, "plant", "converged"}.
Json fitJson(const Identification& id, const IdentifyOptions& opt);
// DIR/identified.json: the capture's path and controllers with the fitted plants.
Json identifiedScenarioJson(const LoadedCapture& c, const Identification& id);
// The lines `identify` prints: parameters with standard errors and a plain verdict.
std::string identifyReport(const Identification& id);

}  // namespace cl::capture
