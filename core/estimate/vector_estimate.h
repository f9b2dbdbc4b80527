// Contour-error vector estimated from the reference point's Frenet frame, after
// Yeh & Hsu (2002, "Estimation of the contouring error vector for the cross-coupled
// control design", cited by seed 002 as ref. 7): the path near the reference point
// P* is replaced by its osculating circle -- centre C = P* + N / kappa, radius
// 1 / kappa, in the osculating plane spanned by the unit tangent T and principal
// normal N -- and the error vector is the one from the tool P to the nearest point
// of that circle:
//   w = (P - C) with its binormal part removed,  Q = C + w / (kappa |w|),  vec = Q - P.
// To second order in e = P* - P this is vec = e - (e.T) T + (kappa / 2) (e.T)^2 N,
// the tangent model plus the bend of the path over the along-track lag. On
// straight pieces (kappa = 0) it is the tangent model's e - (e.T) T. Because it is
// built from vectors it works unchanged in 3-D; the sign and the direction gains
// follow est::alongVector (eps = +-|vec|, dir = vec / eps: the correction moves the
// tool along the vector). Like every reference-point model it degrades when the
// tool lags by a large part of the radius of curvature (seed 002 section 1).
#pragma once

#include "estimate/contour_estimator.h"

namespace cl {

const ModelDesc& vectorEstimatorDesc();

class VectorEstimator final : public EstimatorBase<VectorEstimator> {
 public:
  std::string_view name() const override { return "vector_estimate"; }
  void reset(const EstimatorContext& ctx) override;
  ContourEstimate estimate(const SampleState& s) const;

 private:
  const geo::Curve* curve_ = nullptr;
};

extern template class EstimatorBase<VectorEstimator>;

}  // namespace cl
