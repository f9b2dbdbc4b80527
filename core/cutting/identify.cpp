#include "cutting/identify.h"

#include <cmath>
#include <numbers>

#include "cutting/num_text.h"

namespace cl::cutting {

Identification identify(const CuttingConditions& c, double fxN, double fyN) {
  ArcIntegrals a = arcIntegrals(c);
  Identification out;
  double det = a.sin2 * a.sin2 + a.sinCos * a.sinCos;
  double p = fxN * a.sinCos + fyN * a.sin2;  // = c * det
  double q = fyN * a.sinCos - fxN * a.sin2;  // = c * K_R * det
  double perKt = c.flutes * c.feedPerToothMm() * c.axialDepthMm / (2.0 * std::numbers::pi);
  out.k.ktNmm2 = p / det / perKt;
  out.k.kr = p != 0.0 ? q / p : 0.0;
  if (!(p > 0.0)) {
    out.reason = "the forces need K_T <= 0 (no positive specific cutting force explains them)";
  } else if (out.k.kr < 0.0) {
    out.reason = "the forces need K_R = " + numText(out.k.kr, 4) +
                 " < 0 (a radial force pulling the tool into the work)";
  } else {
    out.physical = true;
  }
  return out;
}

}  // namespace cl::cutting
