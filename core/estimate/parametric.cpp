#include "estimate/parametric.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "estimate/estimate_math.h"

namespace cl {

// The defaults are Settings' member initialisers (ParametricEstimator() uses them);
// each description reads its default from there.
const ModelDesc& parametricEstimatorDesc() {
  static const ModelDesc d = [] {
    using S = ParametricEstimator::Settings;
    const S d0;
    ModelDesc m;
    m.family = "estimator";
    m.type = "parametric";
    m.label = "Contour-error vector (parametric, seed 002)";
    m.doc = "Foot point of the tool on the parametric path, (Q - P) . Q' = 0 by Newton-Raphson from "
            "the previous solution with a bisection fallback (seed 002 eqs 1-4); 2-D and 3-D.";
    m.params = {
        ParamDesc::real(&S::window, "window_mm", "Search window", "mm", d0.window, 0, 1e4,
                        "Half-width of the bracket around the previous solution, in arc length; the "
                        "foot point never moves further than this in one sample.")
            .exclusiveMin()
            .log(),
        ParamDesc::integer(&S::newtonIterations, "newton_iterations", "Newton iterations", d0.newtonIterations, 1, 100,
                           "Newton-Raphson steps before falling back to bisection."),
        ParamDesc::integer(&S::bisectionIterations, "bisection_iterations", "Bisection iterations", d0.bisectionIterations, 1, 200,
                           "Bisection steps of the fallback."),
        ParamDesc::real(&S::tolerance, "tolerance_mm", "Tolerance", "mm", d0.tolerance, 0, 1,
                        "Convergence when a step moves the foot point less than this.")
            .exclusiveMin()
            .log(),
    };
    return m;
  }();
  return d;
}

std::unique_ptr<ContourEstimator> ParametricEstimator::make(const ParamValues& v) {
  return std::make_unique<ParametricEstimator>(paramsFrom<Settings>(parametricEstimatorDesc(), v));
}

void ParametricEstimator::reset(const EstimatorContext& ctx) {
  if (!ctx.curve) throw std::invalid_argument("parametric estimator: no path");
  curve_ = ctx.curve;
  u0_ = curve_->u0();
  u1_ = curve_->u1();
  u_ = u0_;
  first_ = true;
  newtonSteps_ = 0;
  bisected_ = false;
}

namespace {

// Unit tangent, with the limit C''/|C''| where C' vanishes (an involute on its base
// circle): (Q - P) . T has the sign of eq 4's f but stays informative there.
Vec3 unitTangent(const Vec3& d1, const Vec3& d2) {
  const double n1 = d1.norm();
  if (n1 > est::kStationary) return d1 / n1;
  const double n2 = d2.norm();
  return n2 > est::kStationary ? Vec3(d2 / n2) : Vec3::Zero();
}

}  // namespace

double ParametricEstimator::h(double u, const Vec3& p) const {
  Vec3 q, d1, d2;
  curve_->eval(u, q, d1, d2);
  return (q - p).dot(unitTangent(d1, d2));  // seed 002 eq 4, per unit speed
}

double ParametricEstimator::bisect(const Vec3& p, double a, double b, double ha, double speed) {
  bisected_ = true;
  // h(a) < 0 < h(b): the distance falls at a and rises at b; a minimum lies between.
  for (int i = 0; i < st_.bisectionIterations && (b - a) * speed > st_.tolerance; ++i) {
    const double m = 0.5 * (a + b);
    if (m <= a || m >= b) break;  // the bracket is down to adjacent doubles
    const double hm = h(m, p);
    if ((hm < 0) == (ha < 0)) {
      a = m;
      ha = hm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

double ParametricEstimator::solve(const Vec3& p) {
  newtonSteps_ = 0;
  bisected_ = false;
  Vec3 q, d1, d2;
  curve_->eval(u_, q, d1, d2);
  const double speed = d1.norm(), bend = d2.norm();
  // Half-width of the bracket in u for about `window` mm of arc length: the root of
  // |C'| du + |C''| du^2 / 2 = window, which also holds where C' vanishes.
  const double w = st_.window;
  const double du = 2.0 * w / (speed + std::sqrt(speed * speed + 2.0 * bend * w));
  const double a = std::max(u0_, u_ - du), b = std::min(u1_, u_ + du);
  const double hPrev = (q - p).dot(unitTangent(d1, d2));
  const double scale = std::max(speed, w > 0 ? w / std::max(du, 1e-300) : 1.0);

  // Newton-Raphson from the previous solution (seed 002), where C' does not vanish.
  double u = u_;
  for (int i = 0; i < st_.newtonIterations; ++i) {
    if (i > 0) curve_->eval(u, q, d1, d2);
    const double n1 = d1.norm();
    if (!(n1 > est::kStationary)) break;  // f = 0 here says nothing
    const Vec3 r = q - p;
    const double fu = r.dot(d1);
    const double fp = d1.squaredNorm() + r.dot(d2);
    if (!(fp > 0)) break;  // not a minimum of the distance here
    const double un = std::clamp(u - fu / fp, a, b);
    ++newtonSteps_;
    if (std::fabs(un - u) * n1 <= st_.tolerance) return un;
    if ((un == a || un == b) && un == u) break;  // pinned at the bracket edge
    u = un;
  }

  // Bisection on the downhill half of the bracket.
  if (hPrev > 0) {
    const double ha = h(a, p);
    return ha < 0 ? bisect(p, a, u_, ha, scale) : a;
  }
  if (hPrev < 0) {
    const double hb = h(b, p);
    return hb > 0 ? bisect(p, u_, b, hPrev, scale) : b;
  }
  return u_;
}

ContourEstimate ParametricEstimator::estimate(const SampleState& s) {
  if (first_) {
    u_ = curve_->nearest(s.pos).u;  // no previous solution yet: the exact global foot
    first_ = false;
  } else {
    u_ = solve(s.pos);
  }
  Vec3 q, d1, d2;
  curve_->eval(u_, q, d1, d2);
  const double n1 = d1.norm();
  const Vec3 t = n1 > est::kStationary ? Vec3(d1 / n1) : curve_->tangent(u_);
  return est::alongVector(q - s.pos, t);
}

template class EstimatorBase<ParametricEstimator>;

}  // namespace cl
