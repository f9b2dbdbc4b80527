// Variable-gain cross-coupled controller of Koren & Lo (cited by seeds 001 and
// 002): the CCC with the time-varying gains of the circle model,
//   K_rx = -sin theta + kappa e_x / 2,   K_ry = cos theta + kappa e_y / 2
// (seed 001 Table 1, "Koren"; kappa the signed curvature of the path at the
// reference point), computed here from the path and the tracking error whatever
// estimator supplies eps. With the `circle` estimator it is Koren & Lo's
// controller (eps of seed 001 eq 12); with another model it combines that model's
// eps with Koren & Lo's split. c_a = C(eps) K_ra with C as in ccc.h; default
// inject = "error", as the CCC. 2-D only (the gains are defined in XY; a z axis
// gets no correction).
#pragma once

#include "control/contour_common.h"

namespace cl {

const ModelDesc& vgcccDesc();
std::unique_ptr<ContourController> makeVgccc(const ParamValues& v);

class VariableGainCcc final : public InjectingController {
 public:
  explicit VariableGainCcc(const contour::CccParams& p);
  // From values, missing keys taking the defaults of vgcccDesc().
  explicit VariableGainCcc(const ParamValues& v);
  std::string_view type() const override { return "vgccc"; }
  void reset(const ContourControllerContext& ctx, bool keepLearned) override;

 protected:
  Vec3 correction(const SampleState& s, const ContourEstimate& e) override;

 private:
  contour::CccParams params_;
  ContourPid pid_;
  const geo::Curve* curve_ = nullptr;
};

}  // namespace cl
