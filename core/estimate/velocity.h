// Velocity model of Chuang & Liu (seed 001 section III-3, eqs 13-21). With the
// mean unit velocity of reference and tool (eq 14)
//   vbar = (P*' + P') / |P*' + P'|
// and the transit time dt from P* back to the nearest point that minimises
// |E - v_ave vbar dt| (eqs 16-19: dt = (e . vbar) / v_ave), the error vector is the
// part of E across vbar:
//   E_c = E - (e . vbar) vbar = [ vbar_y (e_x vbar_y - e_y vbar_x),
//                                -vbar_x (e_x vbar_y - e_y vbar_x) ]
// and its size e_x vbar_y - e_y vbar_x. Eqs 20-21 as printed read vbar_x in the
// first bracket and in eq 21 where vbar_y is meant; the form above is what eq 19
// substituted in eq 18 gives.
//
// Chuang's gains (K_rx, K_ry) = (vbar_y, -vbar_x) (seed 001 Table 1) make
// eps = K_r . e = e_x vbar_y - e_y vbar_x, which has the opposite sign to eq 9. We
// report eps = e . n with n = (-vbar_y, vbar_x) (SPEC section 9) and dir = n: both
// are Chuang's with the sign flipped, so the correction eps * dir is unchanged.
// The tool velocity is the backward difference of the measured position
// (SampleState::vel). When P*' + P' vanishes (at rest) vbar is undefined and the
// path tangent at the reference point is used instead. 2-D only.
#pragma once

#include "estimate/contour_estimator.h"

namespace cl {

const ModelDesc& velocityEstimatorDesc();

class VelocityEstimator final : public EstimatorBase<VelocityEstimator> {
 public:
  std::string_view name() const override { return "velocity"; }
  void reset(const EstimatorContext& ctx) override;
  ContourEstimate estimate(const SampleState& s) const;

 private:
  const geo::Curve* curve_ = nullptr;
};

extern template class EstimatorBase<VelocityEstimator>;

}  // namespace cl
