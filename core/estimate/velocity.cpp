#include "estimate/velocity.h"

#include <cmath>
#include <stdexcept>

#include "estimate/estimate_math.h"

namespace cl {

const ModelDesc& velocityEstimatorDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "estimator";
    m.type = "velocity";
    m.label = "Velocity (Chuang & Liu)";
    m.doc = "Tracking error projected across the mean unit velocity of reference and tool "
            "(seed 001 eqs 13-21, with eqs 20-21 corrected); gains of Table 1. 2-D only.";
    return m;
  }();
  return d;
}

void VelocityEstimator::reset(const EstimatorContext& ctx) {
  if (!ctx.curve) throw std::invalid_argument("velocity estimator: no path");
  curve_ = ctx.curve;
}

ContourEstimate VelocityEstimator::estimate(const SampleState& s) const {
  // seed 001 eq 14: mean unit velocity of reference and tool.
  double vx = s.refVel.x() + s.vel.x(), vy = s.refVel.y() + s.vel.y();
  const double len = std::sqrt(vx * vx + vy * vy);
  if (len > 1e-12) {
    vx /= len;
    vy /= len;
  } else {
    const Vec3 t = est::referenceTangent(s, *curve_);
    vx = t.x();
    vy = t.y();
  }
  ContourEstimate out;
  // seed 001 eq 21 (corrected) with the sign of eq 9: eps = e_y vbar_x - e_x vbar_y.
  out.eps = s.err.y() * vx - s.err.x() * vy;
  out.dir = Vec3(-vy, vx, 0.0);
  out.vec = out.eps * out.dir;  // seed 001 eq 20 (corrected)
  return out;
}

template class EstimatorBase<VelocityEstimator>;

}  // namespace cl
