#include "estimate/circle.h"

#include <cmath>
#include <stdexcept>

#include "estimate/estimate_math.h"

namespace cl {

const ModelDesc& circleEstimatorDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "estimator";
    m.type = "circle";
    m.label = "Circle (Koren & Lo)";
    m.doc = "The path near the reference point replaced by its osculating circle (radius from the "
            "curve's curvature); seed 001 eqs 10-12, gains of Table 1. 2-D only.";
    m.params = {
        ParamDesc::choice(&CircleEstimator::Params::form, "form", "Form",
                          {{"taylor", CircleEstimator::Form::Taylor}, {"exact", CircleEstimator::Form::Exact}},
                          CircleEstimator::Form::Taylor,
                          "taylor: the second-order model of seed 001 eq 12 (as in seed 001 Tables 3-7); "
                          "exact: the distance to the osculating circle, eq 10 (as in seed 002 Fig. 6)."),
    };
    return m;
  }();
  return d;
}

std::unique_ptr<ContourEstimator> CircleEstimator::make(const ParamValues& v) {
  return std::make_unique<CircleEstimator>(paramsFrom<Params>(circleEstimatorDesc(), v).form);
}

void CircleEstimator::reset(const EstimatorContext& ctx) {
  if (!ctx.curve) throw std::invalid_argument("circle estimator: no path");
  curve_ = ctx.curve;
}

ContourEstimate CircleEstimator::estimate(const SampleState& s) const {
  Vec3 t;
  double kappa = 0.0;
  est::referenceXY(s, *curve_, t, kappa);
  return koren(s.err, t, kappa, form_);
}

template class EstimatorBase<CircleEstimator>;

}  // namespace cl
