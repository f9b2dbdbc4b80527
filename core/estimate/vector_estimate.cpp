#include "estimate/vector_estimate.h"

#include <stdexcept>

#include "estimate/estimate_math.h"

namespace cl {

const ModelDesc& vectorEstimatorDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "estimator";
    m.type = "vector_estimate";
    m.label = "Error vector from the Frenet frame (Yeh & Hsu)";
    m.doc = "Vector from the tool to the nearest point of the osculating circle at the reference "
            "point (Yeh & Hsu 2002, cited by seed 002); gains along the vector. 2-D and 3-D.";
    return m;
  }();
  return d;
}

void VectorEstimator::reset(const EstimatorContext& ctx) {
  if (!ctx.curve) throw std::invalid_argument("vector_estimate estimator: no path");
  curve_ = ctx.curve;
}

ContourEstimate VectorEstimator::estimate(const SampleState& s) const {
  const est::LocalFrame f = est::referenceFrame(s, *curve_);
  const Vec3& e = s.err;
  // A circle flatter than this over the lag is a line to double precision.
  if (f.kappa * e.norm() > 1e-12) {
    const Vec3 centre = s.ref + f.normal / f.kappa;
    const Vec3 binormal = f.t.cross(f.normal);
    Vec3 w = s.pos - centre;
    w -= w.dot(binormal) * binormal;  // into the osculating plane
    const double wn = w.norm();
    if (wn > 0) {
      const Vec3 q = centre + w / (f.kappa * wn);
      // Tangent of the circle at q in the direction of travel (B x (-N) = T at P*).
      return est::alongVector(q - s.pos, binormal.cross(w / wn));
    }
  }
  return est::alongVector(e - e.dot(f.t) * f.t, f.t);  // straight: the tangent model
}

template class EstimatorBase<VectorEstimator>;

}  // namespace cl
