// The table of contour-error models, by name (SPEC section 4).
#include <stdexcept>

#include "estimate/circle.h"
#include "estimate/contour_estimator.h"
#include "estimate/knot_point.h"
#include "estimate/parametric.h"
#include "estimate/tangent.h"
#include "estimate/vector_estimate.h"
#include "estimate/velocity.h"

namespace cl {

namespace {

template <class E>
std::unique_ptr<ContourEstimator> makePlain(const ParamValues&) {
  return std::make_unique<E>();
}

}  // namespace

const std::vector<EstimatorEntry>& estimatorTable() {
  static const std::vector<EstimatorEntry> table = {
      {&tangentEstimatorDesc(), &makePlain<TangentEstimator>},
      {&circleEstimatorDesc(), &CircleEstimator::make},
      {&velocityEstimatorDesc(), &makePlain<VelocityEstimator>},
      {&vectorEstimatorDesc(), &makePlain<VectorEstimator>},
      {&knotPointEstimatorDesc(), &KnotPointEstimator::make},
      {&parametricEstimatorDesc(), &ParametricEstimator::make},
  };
  return table;
}

std::vector<const ModelDesc*> estimatorDescs() {
  std::vector<const ModelDesc*> out;
  for (const auto& e : estimatorTable()) out.push_back(e.desc);
  return out;
}

std::unique_ptr<ContourEstimator> makeEstimator(const ModelConfig& cfg) {
  for (const auto& e : estimatorTable())
    if (e.desc->type == cfg.type) return e.make(cfg.values);
  throw InputError({}, "unknown estimator '" + cfg.type + "'");
}

}  // namespace cl
