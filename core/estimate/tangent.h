// Tangent model of Kulkarni & Srinivasan (seed 001 section III-1, eq 9):
//   eps = e_y cos(theta) - e_x sin(theta)
// with e = reference - tool and theta the angle of the path tangent at the
// reference point; direction gains (K_rx, K_ry) = (-sin theta, cos theta)
// (seed 001 Table 1). Exact on straight lines; on a curve of radius R the
// neglected along-track part of e bends away from the path, so the error of the
// estimate grows like e_t^2 / (2R).
//
// 3-D: the error vector is the part of e across the tangent, e - (e.t) t; its
// length is |eps| and the sign follows SPEC section 9 (see est::fromVector).
#pragma once

#include "estimate/contour_estimator.h"

namespace cl {

const ModelDesc& tangentEstimatorDesc();

class TangentEstimator final : public EstimatorBase<TangentEstimator> {
 public:
  std::string_view name() const override { return "tangent"; }
  void reset(const EstimatorContext& ctx) override;
  ContourEstimate estimate(const SampleState& s) const;

 private:
  const geo::Curve* curve_ = nullptr;
  int naxes_ = 2;
};

extern template class EstimatorBase<TangentEstimator>;

}  // namespace cl
