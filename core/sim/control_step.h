// Stage 2 and 3 of a run: the axis runtimes and the per-sample control step.
// One step: what the controllers see at sample k (measured positions, errors, the
// reference) -> the in-loop estimate -> both corrections of the contour controller
// (one call) -> the axis controllers -> the cutting load -> the plants advance one
// period. The caller reads the true tool position of the sample (before the plants
// advance) for the exact contour error.
#pragma once

#include <memory>
#include <vector>

#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "motion/interpolator.h"
#include "sim/axis_runtime.h"
#include "sim/disturbance.h"
#include "sim/sample.h"
#include "sim/scenario.h"

namespace cl::sim {

// What one control step produced.
struct StepResult {
  SampleState state;             // what the controllers saw (measured positions)
  Vec3 truePos = Vec3::Zero();   // true table position at the sample (before the step)
  Vec3 applied = Vec3::Zero();   // plant inputs after saturation
  double epsControl = 0.0;       // the estimate the contour controller used (0 if none)
};

class ControlStep {
 public:
  // Builds the axes, the in-loop estimator and the contour controller of `s`.
  ControlStep(const Scenario& s, const geo::Curve& path);
  int naxes() const { return naxes_; }
  double T() const { return T_; }
  // Starts pass `pass` (1-based) with the axes at the first reference point;
  // learned state carries over from pass to pass.
  void reset(const Vec3& start, int pass);
  // Sample k: reference `ref` (zero velocity and acceleration while settling).
  StepResult step(std::size_t k, const motion::Knot& ref, bool settling);
  // After a pass (the neuro controller checks its weights here).
  void endPass(int pass) { cc_->endPass(pass); }
  const EstimatorContext& estimatorContext() const { return ectx_; }

 private:
  double T_;
  int naxes_;
  std::vector<AxisRuntime> axes_;
  std::unique_ptr<ContourController> cc_;
  bool hasCC_ = false;
  std::unique_ptr<ContourEstimator> est_;
  bool runEstimator_ = false;
  Disturbance dist_;
  EstimatorContext ectx_;
  ContourControllerContext cctx_;
  Vec3 prevMeas_ = Vec3::Zero();
  Vec3 lastInput_ = Vec3::Zero();
};

}  // namespace cl::sim
