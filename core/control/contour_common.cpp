#include "control/contour_common.h"

namespace cl::contour {

ParamDesc injectParam(const char* def, const char* why) {
  return ParamDesc::choice("inject", "Correction enters at", {"error", "output"}, def,
                           std::string("error: added to the axis errors before the axis controllers (mm); "
                                       "output: added to the axis controller outputs (plant input units). ") +
                               why);
}

Inject injectFrom(const ParamValues& v) {
  return v.has("inject") && v.text("inject") == "output" ? Inject::Output : Inject::Error;
}

std::vector<ParamDesc> cccGainParams(const char* gainDoc) {
  return {
      ParamDesc::real("gain", "Cross-coupling gain G", "", 1.0, 0, 1e4, gainDoc).log().tune(),
      ParamDesc::real("kp", "Proportional gain", "", 1.0, 0, 1e4,
                      "PID on the contour error, scaled by G: c = G (kp eps + ki sum eps T + kd d eps/dt). "
                      "With kp = 1, ki = kd = 0 it is Koren's constant gain G.")
          .log()
          .tune(),
      ParamDesc::real("ki", "Integral gain", "1/s", 0.0, 0, 1e6, "Integral action on the contour error.")
          .log()
          .tune(),
      ParamDesc::real("kd", "Derivative gain", "s", 0.0, 0, 1e3,
                      "Derivative action on the contour error (backward difference).")
          .log()
          .tune(),
  };
}

ContourPid pidFrom(const ParamValues& v, double T) {
  const double g = v.get("gain", 1.0);
  return ContourPid(g * v.get("kp", 1.0), g * v.get("ki", 0.0), g * v.get("kd", 0.0), T);
}

}  // namespace cl::contour
