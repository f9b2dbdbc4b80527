// Contour controllers that sit on top of the per-axis controllers: CCC (Koren),
// variable-gain CCC (Koren & Lo), CEC (seed 002 Fig. 2), neuro-contouring (seed 000).
//
// Each sample the simulation asks first for a correction added to the axis
// errors (before the axis controllers), then for one added to the axis
// controller outputs (after them). A controller uses either or both.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "estimate/contour_estimator.h"
#include "util/param.h"

namespace cl {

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
  virtual Vec3 errorCorrection(const SampleState& s, const ContourEstimate& e) {
    (void)s; (void)e;
    return Vec3::Zero();
  }
  virtual Vec3 outputCorrection(const SampleState& s, const ContourEstimate& e, const Vec3& axisOutputs) {
    (void)s; (void)e; (void)axisOutputs;
    return Vec3::Zero();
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
