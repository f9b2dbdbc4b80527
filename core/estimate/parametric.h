// Contour-error vector on the parametric curve (seed 002 section 2, eqs 1-4): the
// error vector runs from the tool P to the point Q(u) of the path where it meets
// the path at a right angle,
//   (Q(u) - P) . Q'(u) = 0                                         (eq 4)
// solved every sample by Newton-Raphson from the previous sample's solution, with
// a bisection fallback (seed 002: "a combination of Newton-Raphson and bisection").
// The search is confined to a bracket of about +-`window_mm` of arc length around
// the previous solution, so it follows the local foot point and never jumps to a
// far branch of the path. The first sample starts from the exact global nearest
// point.
//
// f(u) = (Q - P) . Q' is the derivative of |Q - P|^2 / 2; a minimum of the distance
// is a root where f goes from - to +, so Newton steps are taken only where
// f' = |Q'|^2 + (Q - P) . Q'' > 0. When Newton fails (f' <= 0, the bracket edge, a
// corner where Q' jumps, a point where Q' vanishes, or no convergence in
// `newton_iterations`), bisection runs on the half-bracket on the downhill side of
// the previous solution, on h = (Q - P) . Q'/|Q'| (the sign of f, but informative
// where Q' = 0 too, with the limit tangent there); without a sign change there,
// the bracket end (the nearest point of that half) is taken.
// eps = +-|Q - P| and gains along the vector (est::alongVector); 2-D and 3-D.
#pragma once

#include "estimate/contour_estimator.h"

namespace cl {

const ModelDesc& parametricEstimatorDesc();

class ParametricEstimator final : public EstimatorBase<ParametricEstimator> {
 public:
  struct Settings {
    double window = 5.0;      // mm of arc length either side of the previous solution
    int newtonIterations = 8;
    int bisectionIterations = 60;
    double tolerance = 1e-10;  // mm, on the step |du| |Q'|
  };
  explicit ParametricEstimator(const Settings& st) : st_(st) {}
  ParametricEstimator() : ParametricEstimator(Settings{}) {}
  static std::unique_ptr<ContourEstimator> make(const ParamValues& v);

  std::string_view name() const override { return "parametric"; }
  void reset(const EstimatorContext& ctx) override;
  ContourEstimate estimate(const SampleState& s);

  double lastU() const { return u_; }
  // How the last sample was solved: Newton steps taken and whether bisection ran.
  int lastNewtonSteps() const { return newtonSteps_; }
  bool lastUsedBisection() const { return bisected_; }

 private:
  // Solves eq 4 near u_ for the tool at p; returns the foot parameter.
  double solve(const Vec3& p);
  double bisect(const Vec3& p, double a, double b, double ha, double speed);
  // (Q(u) - P) . T(u): eq 4 divided by |Q'|, defined also where Q' vanishes.
  double h(double u, const Vec3& p) const;

  Settings st_;
  const geo::Curve* curve_ = nullptr;
  double u0_ = 0.0, u1_ = 1.0;
  double u_ = 0.0;
  bool first_ = true;
  int newtonSteps_ = 0;
  bool bisected_ = false;
};

extern template class EstimatorBase<ParametricEstimator>;

}  // namespace cl
