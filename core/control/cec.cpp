#include "control/cec.h"

#include <cmath>

namespace cl {

const ModelDesc& cecDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "contour_controller";
    m.type = "cec";
    m.label = "Contour error controller (CEC, seed 002)";
    m.doc = "PID on the contour error and a distributor along the contour-error vector, 2 or 3 axes "
            "(seed 002 Fig. 2). Use with the parametric estimator.";
    m.params = {
        ParamDesc::real(&CecParams::kp, "kp", "Proportional gain K_cp", "", 7.0, 0, 1e4, "seed 002 section 3: 7.").log().tune(),
        ParamDesc::real(&CecParams::ki, "ki", "Integral gain K_ci", "1/s", 50.0, 0, 1e6, "seed 002 section 3: 50.").log().tune(),
        ParamDesc::real(&CecParams::kd, "kd", "Derivative gain K_cd", "s", 0.5, 0, 1e3, "seed 002 section 3: 0.5.").log().tune(),
        ParamDesc::boolean(&CecParams::isSigned, "signed", "Signed error", false,
                           "false: PID on the magnitude of the contour-error vector, as in seed 002; true: on "
                           "the signed error, whose integral unwinds when the tool crosses the path."),
        contour::injectParam<CecParams>(Inject::Output, "Default output: in seed 002 Fig. 2 the distributor drives the axes "
                                       "beside the position controllers."),
    };
    return m;
  }();
  return d;
}

std::unique_ptr<ContourController> makeCec(const ParamValues& v) {
  return std::make_unique<ContourErrorController>(v);
}

ContourErrorController::ContourErrorController(const ParamValues& v)
    : ContourErrorController(paramsFrom<CecParams>(cecDesc(), v)) {}

ContourErrorController::ContourErrorController(const CecParams& p) : InjectingController(p.inject), params_(p) {}

void ContourErrorController::reset(const ContourControllerContext& ctx, bool) {
  pid_ = ContourPid(params_.kp, params_.ki, params_.kd, ctx.T);
}

Vec3 ContourErrorController::correction(const SampleState&, const ContourEstimate& e) {
  // The distributor's unit vector d with eps d = vec (tool -> path).
  Vec3 d = e.dir;
  const double vn = e.vec.norm();
  if (vn > 0 && e.eps != 0) d = e.vec / e.eps;
  const double dn = d.norm();
  if (dn > 0) d /= dn;
  if (params_.isSigned) return pid_.update(e.eps) * d;
  // seed 002 as printed: PID on |vec|, output along vec / |vec|.
  const double out = pid_.update(std::fabs(e.eps));
  return e.eps < 0 ? Vec3(-out * d) : Vec3(out * d);
}

}  // namespace cl
