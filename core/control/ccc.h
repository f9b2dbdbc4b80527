// Cross-coupled controller of Koren (seed 001 section V, Fig. 8): a gain G -- or a
// PID scaled by G -- on the estimated contour error eps, split to the axes by the
// estimator's direction gains K_r (seed 001 Table 1):
//   c_a = C(eps) K_ra,   C(eps) = G (kp eps + ki sum eps T + kd (eps_k - eps_{k-1}) / T).
// Works with any estimator. With eps = e . n the correction c = C n pushes the tool
// along the normal towards the path (for eps > 0 the tool is right of travel and n
// points left). Default inject = "error": seed 001 Fig. 8 feeds the split
// correction into each axis controller together with the axis error. With G = 0
// the correction is exactly zero and the run equals the axis controllers alone.
#pragma once

#include "control/contour_common.h"

namespace cl {

const ModelDesc& cccDesc();
std::unique_ptr<ContourController> makeCcc(const ParamValues& v);

class CrossCoupledController final : public InjectingController {
 public:
  explicit CrossCoupledController(const contour::CccParams& p);
  // From values, missing keys taking the defaults of cccDesc().
  explicit CrossCoupledController(const ParamValues& v);
  std::string_view type() const override { return "ccc"; }
  void reset(const ContourControllerContext& ctx, bool keepLearned) override;

 protected:
  Vec3 correction(const SampleState& s, const ContourEstimate& e) override;

 private:
  contour::CccParams params_;
  ContourPid pid_;
};

}  // namespace cl
