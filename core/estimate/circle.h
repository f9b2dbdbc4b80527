// Circle model of Koren & Lo (variable-gain cross-coupling; seed 001 section
// III-2, eqs 10-12): near the reference point P* the path is replaced by its
// osculating circle, centre C = P* + n / kappa, radius R = 1 / |kappa|, where kappa
// is the signed curvature of the path at the reference point -- seed 001 notes that
// Koren gave no general formula for R; ours is the curve's own,
// Curve::signedCurvatureXY(refU), read from the reference velocity and acceleration
// the interpolator computed from the curve there (est::referenceFrame).
//
// Two forms (parameter `form`):
//  - "taylor" (default, eq 12, the model of seed 001 Tables 3-7):
//      eps = -e_x (sin theta - kappa e_x / 2) + e_y (cos theta + kappa e_y / 2)
//          = e . n + kappa |e|^2 / 2
//    with the signed curvature in place of 1/R so that clockwise turns flip the
//    quadratic term (eq 11 is derived for a counter-clockwise circle);
//  - "exact" (eq 10 on the osculating circle, what seed 002 Fig. 6 evaluates:
//    0.377 mm at its 350th point): eps = sgn(kappa) (|P - C| - R), computed as
//      eps = (2 e.n + kappa |e|^2) / (1 + sqrt(1 + 2 kappa e.n + kappa^2 |e|^2)),
//    an algebraically equal form that stays accurate as kappa -> 0 (it becomes e.n).
// Direction gains of both forms: Koren's (seed 001 Table 1)
//   K_rx = -sin theta + kappa e_x / 2,  K_ry = cos theta + kappa e_y / 2,
// so that eps = K_r . e for the Taylor form. 2-D only.
#pragma once

#include <algorithm>
#include <cmath>

#include "estimate/contour_estimator.h"

namespace cl {

const ModelDesc& circleEstimatorDesc();

class CircleEstimator final : public EstimatorBase<CircleEstimator> {
 public:
  enum class Form { Taylor, Exact };
  struct Params {  // bound to circleEstimatorDesc(), which holds the default
    Form form = Form::Taylor;
  };
  explicit CircleEstimator(Form form = Form::Taylor) : form_(form) {}
  static std::unique_ptr<ContourEstimator> make(const ParamValues& v);

  std::string_view name() const override { return "circle"; }
  void reset(const EstimatorContext& ctx) override;
  ContourEstimate estimate(const SampleState& s) const;

  // Koren & Lo's estimate and gains for a tracking error e at a path point with unit
  // tangent t and signed curvature kappa (also used by the variable-gain CCC).
  static ContourEstimate koren(const Vec3& e, const Vec3& t, double kappa, Form form);

 private:
  Form form_;
  const geo::Curve* curve_ = nullptr;
};

inline ContourEstimate CircleEstimator::koren(const Vec3& e, const Vec3& t, double kappa, Form form) {
  ContourEstimate out;
  const double ex = e.x(), ey = e.y();
  const double sn = t.y(), cs = t.x();  // sin theta, cos theta of the unit tangent
  const double en = -ex * sn + ey * cs;  // e . n, seed 001 eq 9
  const double e2 = ex * ex + ey * ey;
  // Koren's gains (seed 001 Table 1, 1/R -> signed curvature).
  out.dir = Vec3(-sn + 0.5 * kappa * ex, cs + 0.5 * kappa * ey, 0.0);
  if (form == Form::Taylor) {
    out.eps = en + 0.5 * kappa * e2;  // seed 001 eq 12
  } else {
    // seed 001 eq 10 on the osculating circle, rationalised (see the top of this file).
    const double root = std::sqrt(std::max(0.0, 1.0 + 2.0 * kappa * en + kappa * kappa * e2));
    out.eps = (2.0 * en + kappa * e2) / (1.0 + root);
    // The vector to the nearest point of the circle: along P - C (P = P* - e), of
    // length |eps|, pointing back towards the circle.
    if (kappa != 0.0) {
      const Vec3 fromCentre(-ex + sn / kappa, -ey - cs / kappa, 0.0);  // P - C
      const double r = fromCentre.norm();
      if (r > 0.0) {
        out.vec = (kappa > 0 ? -out.eps : out.eps) / r * fromCentre;
        return out;
      }
    }
  }
  out.vec = out.eps * Vec3(-sn, cs, 0.0);
  return out;
}

extern template class EstimatorBase<CircleEstimator>;

}  // namespace cl
