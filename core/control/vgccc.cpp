#include "control/vgccc.h"

#include <stdexcept>

#include "estimate/circle.h"
#include "estimate/estimate_math.h"

namespace cl {

const ModelDesc& vgcccDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "contour_controller";
    m.type = "vgccc";
    m.label = "Variable-gain CCC (Koren & Lo)";
    m.doc = "CCC whose axis split uses the circle model's variable gains -sin theta + kappa e_x / 2, "
            "cos theta + kappa e_y / 2 (seed 001 Table 1; compared in seed 002 Table 2). Use with the "
            "circle estimator.";
    m.params = contour::cccGainParams("Cross-coupling gain G.");
    m.params.push_back(contour::injectParam<contour::CccParams>(Inject::Error, "Default error, as the CCC of seed 001 Fig. 8."));
    return m;
  }();
  return d;
}

std::unique_ptr<ContourController> makeVgccc(const ParamValues& v) { return std::make_unique<VariableGainCcc>(v); }

VariableGainCcc::VariableGainCcc(const ParamValues& v)
    : VariableGainCcc(paramsFrom<contour::CccParams>(vgcccDesc(), v)) {}

VariableGainCcc::VariableGainCcc(const contour::CccParams& p)
    : InjectingController(p.inject), params_(p), pid_(contour::pidFrom(p, 1e-3)) {}

void VariableGainCcc::reset(const ContourControllerContext& ctx, bool) {
  if (!ctx.curve) throw std::invalid_argument("vgccc: no path");
  curve_ = ctx.curve;
  pid_ = contour::pidFrom(params_, ctx.T);
}

Vec3 VariableGainCcc::correction(const SampleState& s, const ContourEstimate& e) {
  const est::LocalFrame f = est::frameAt(*curve_, s.refU);
  const Vec3 gains = CircleEstimator::koren(s.err, f.t, f.kappaXY, CircleEstimator::Form::Taylor).dir;
  return pid_.update(e.eps) * gains;
}

}  // namespace cl
