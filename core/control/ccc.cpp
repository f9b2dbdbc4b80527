#include "control/ccc.h"

namespace cl {

const ModelDesc& cccDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "contour_controller";
    m.type = "ccc";
    m.label = "Cross-coupled controller (Koren)";
    m.doc = "Gain or PID on the estimated contour error, split to the axes by the estimator's direction "
            "gains K_r (seed 001 section V, Fig. 8, Table 1).";
    m.params = contour::cccGainParams("Cross-coupling gain G of seed 001 Fig. 8 (Fig. 11 sweeps it; 0 = axis "
                                      "controllers only).");
    m.params.push_back(contour::injectParam<contour::CccParams>(Inject::Error, "Default error: seed 001 Fig. 8 feeds the correction "
                                                     "into the axis controllers."));
    return m;
  }();
  return d;
}

std::unique_ptr<ContourController> makeCcc(const ParamValues& v) {
  return std::make_unique<CrossCoupledController>(v);
}

CrossCoupledController::CrossCoupledController(const ParamValues& v)
    : CrossCoupledController(paramsFrom<contour::CccParams>(cccDesc(), v)) {}

CrossCoupledController::CrossCoupledController(const contour::CccParams& p)
    : InjectingController(p.inject), params_(p), pid_(contour::pidFrom(p, 1e-3)) {}

void CrossCoupledController::reset(const ContourControllerContext& ctx, bool) {
  pid_ = contour::pidFrom(params_, ctx.T);
}

Vec3 CrossCoupledController::correction(const SampleState&, const ContourEstimate& e) {
  return pid_.update(e.eps) * e.dir;  // c_a = C(eps) K_ra
}

}  // namespace cl
