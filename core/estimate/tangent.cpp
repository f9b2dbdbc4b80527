#include "estimate/tangent.h"

#include <stdexcept>

#include "estimate/estimate_math.h"

namespace cl {

const ModelDesc& tangentEstimatorDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "estimator";
    m.type = "tangent";
    m.label = "Tangent (Kulkarni & Srinivasan)";
    m.doc = "Tracking error projected on the normal of the path tangent at the reference point "
            "(seed 001 eq 9); gains (-sin theta, cos theta) (Table 1). Exact on lines; 2-D and 3-D.";
    return m;
  }();
  return d;
}

void TangentEstimator::reset(const EstimatorContext& ctx) {
  if (!ctx.curve) throw std::invalid_argument("tangent estimator: no path");
  curve_ = ctx.curve;
  naxes_ = ctx.naxes;
}

ContourEstimate TangentEstimator::estimate(const SampleState& s) const {
  const Vec3 t = est::referenceTangent(s, *curve_);
  if (naxes_ < 3) return est::acrossLine2D(s.err, t);  // seed 001 eq 9: e . (-sin theta, cos theta)
  return est::alongVector(s.err - s.err.dot(t) * t, t);
}

template class EstimatorBase<TangentEstimator>;

}  // namespace cl
