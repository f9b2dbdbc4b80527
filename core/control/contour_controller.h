// Contour controllers that sit on top of the per-axis controllers: CCC (Koren),
// variable-gain CCC (Koren & Lo), CEC (seed 002 Fig. 2), neuro-contouring (seed 000).
//
// Each sample the simulation asks once for both corrections: one added to the
// axis errors (before the axis controllers) and one added to the axis controller
// outputs (after them). A controller uses either or both; neither depends on the
// axis controllers' outputs of this sample (what the previous sample commanded is
// in SampleState::lastInput), so no caller has to keep two calls in order.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "estimate/contour_estimator.h"
#include "util/param.h"

namespace cl {

// What a contour controller adds to the axis loops at one sample.
struct ContourCorrection {
  Vec3 error = Vec3::Zero();   // added to the axis errors, mm (the axis controllers shape it)
  Vec3 output = Vec3::Zero();  // added to the axis controller outputs, plant input units
};

struct ContourControllerContext {
  double T = 1e-3;
  int naxes = 2;
  const geo::Curve* curve = nullptr;
  std::string baseDir{};  // the scenario's folder: relative file names (e.g. saved weights) resolve here
};

class ContourController {
 public:
  virtual ~ContourController() = default;
  virtual std::string_view type() const = 0;
  // Called before every pass over the path. keepLearned = true between the passes
  // of one run (learned weights carry over); false for a fresh run.
  virtual void reset(const ContourControllerContext& ctx, bool keepLearned) = 0;
  // Whether an estimator must run in the loop for this controller.
  virtual bool needsEstimate() const { return true; }
  // Both corrections of this sample (components beyond s.naxes are 0). Called
  // once per sample, in sample order; the default is no correction.
  virtual ContourCorrection correct(const SampleState& s, const ContourEstimate& e) {
    (void)s; (void)e;
    return {};
  }
  // Called after each pass (the neuro controller checks its weights here).
  virtual void endPass(int pass) { (void)pass; }
};

using ContourControllerFactory = std::unique_ptr<ContourController> (*)(const ParamValues&);
struct ContourControllerEntry {
  const ModelDesc* desc;
  ContourControllerFactory make;
};
// none, ccc, vgccc, cec, neuro
const std::vector<ContourControllerEntry>& contourControllerTable();
std::vector<const ModelDesc*> contourControllerDescs();
std::unique_ptr<ContourController> makeContourController(const ModelConfig& cfg);

}  // namespace cl
