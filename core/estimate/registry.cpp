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
      // description               factory                             3-D
      {&tangentEstimatorDesc(), &makePlain<TangentEstimator>, true},
      {&circleEstimatorDesc(), &CircleEstimator::make, false},
      {&velocityEstimatorDesc(), &makePlain<VelocityEstimator>, false},
      {&vectorEstimatorDesc(), &makePlain<VectorEstimator>, true},
      {&knotPointEstimatorDesc(), &KnotPointEstimator::make, true},
      {&parametricEstimatorDesc(), &ParametricEstimator::make, true},
  };
  return table;
}

const EstimatorEntry* findEstimator(std::string_view name) {
  for (const auto& e : estimatorTable())
    if (e.desc->type == name) return &e;
  return nullptr;
}

std::string estimators3DList() {
  std::vector<const ModelDesc*> three;
  for (const auto& e : estimatorTable())
    if (e.supports3D) three.push_back(e.desc);
  return listTypes(three);
}

bool ContourEstimator::supports3D() const {
  const EstimatorEntry* e = findEstimator(name());
  return e && e->supports3D;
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
