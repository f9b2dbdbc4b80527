#include "control/contour_common.h"

namespace cl::contour {

std::vector<ParamDesc> cccGainParams(const char* gainDoc) {
  return {
      ParamDesc::real(&CccParams::gain, "gain", "Cross-coupling gain G", "", 1.0, 0, 1e4, gainDoc).log().tune(),
      ParamDesc::real(&CccParams::kp, "kp", "Proportional gain", "", 1.0, 0, 1e4,
                      "PID on the contour error, scaled by G: c = G (kp eps + ki sum eps T + kd d eps/dt). "
                      "With kp = 1, ki = kd = 0 it is Koren's constant gain G.")
          .log()
          .tune(),
      ParamDesc::real(&CccParams::ki, "ki", "Integral gain", "1/s", 0.0, 0, 1e6, "Integral action on the contour error.")
          .log()
          .tune(),
      ParamDesc::real(&CccParams::kd, "kd", "Derivative gain", "s", 0.0, 0, 1e3,
                      "Derivative action on the contour error (backward difference).")
          .log()
          .tune(),
  };
}

}  // namespace cl::contour
