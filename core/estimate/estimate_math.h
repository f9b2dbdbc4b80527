// Small geometric helpers shared by the contour-error models: the local frame of
// the path at a parameter, and the one rule that turns an error vector into the
// signed estimate and direction gains of SPEC section 9.
#pragma once

#include <Eigen/Geometry>

#include <cmath>

#include "estimate/contour_estimator.h"

namespace cl::est {

// Below this speed |dC/du| (mm per unit of u) a derivative counts as zero.
inline constexpr double kStationary = 1e-14;

// Left normal of a direction in the XY plane (not normalised when the direction
// has a z component; only its sign matters for the 3-D rule below).
inline Vec3 leftNormalXY(const Vec3& t) { return Vec3(-t.y(), t.x(), 0.0); }

// The path at one parameter: point, unit tangent, signed XY curvature (positive
// when turning left) and, for 3-D use, the curvature and unit principal normal.
struct LocalFrame {
  Vec3 p = Vec3::Zero();
  Vec3 t = Vec3::UnitX();
  double kappaXY = 0.0;      // 1/mm, signed (2-D paths)
  double kappa = 0.0;        // 1/mm, >= 0
  Vec3 normal = Vec3::Zero();  // principal normal (towards the centre of curvature); 0 on straight pieces
};

// One eval() of the curve. At a stationary point (|C'| = 0, e.g. an involute on its
// base circle) the tangent is the limit C''/|C''| and the curvature is taken as 0.
inline LocalFrame frameAt(const geo::Curve& c, double u) {
  LocalFrame f;
  Vec3 d1, d2;
  c.eval(u, f.p, d1, d2);
  const double s = d1.norm();
  if (!(s > kStationary)) {
    const double s2 = d2.norm();
    if (s2 > kStationary) f.t = d2 / s2;
    return f;
  }
  f.t = d1 / s;
  const double sxy2 = d1.x() * d1.x() + d1.y() * d1.y();
  if (sxy2 > kStationary * kStationary) f.kappaXY = (d1.x() * d2.y() - d1.y() * d2.x()) / (sxy2 * std::sqrt(sxy2));
  // Principal normal: the part of C'' across the tangent, |C' x C''| / |C'|^3.
  const Vec3 across = d2 - d2.dot(f.t) * f.t;
  const double an = across.norm();
  if (an > kStationary) {
    f.kappa = an / (s * s);
    f.normal = across / an;
  }
  return f;
}

// The path at the reference point of a sample. The interpolator has already
// evaluated the curve there: the reference velocity is v t and the reference
// acceleration a t + v^2 kappa N (motion/interpolator.cpp), so
//   t = v / |v|,  kappa N = (a - (a.t) t) / |v|^2,  kappa_xy = (v_x a_y - v_y a_x) / |v_xy|^3,
// the same numbers as Curve::tangent / curvature / signedCurvatureXY at refU at a
// fraction of the cost. Where the reference is at rest (a profile's start, the
// settling time after the end) the curve is evaluated at refU instead.
inline LocalFrame referenceFrame(const SampleState& s, const geo::Curve& c) {
  const Vec3& v = s.refVel;
  const double v2 = v.squaredNorm();
  if (!(v2 > 1e-18)) return frameAt(c, s.refU);
  LocalFrame f;
  f.p = s.ref;
  const double vn = std::sqrt(v2);
  f.t = v / vn;
  const Vec3& a = s.refAcc;
  const Vec3 kvec = (a - a.dot(f.t) * f.t) / v2;
  const double k = kvec.norm();
  if (k > 0) {
    f.kappa = k;
    f.normal = kvec / k;
  }
  const double vxy2 = v.x() * v.x() + v.y() * v.y();
  if (vxy2 > 1e-18) f.kappaXY = (v.x() * a.y() - v.y() * a.x()) / (vxy2 * std::sqrt(vxy2));
  return f;
}

// Only the unit tangent and signed XY curvature of referenceFrame() (2-D models).
inline void referenceXY(const SampleState& s, const geo::Curve& c, Vec3& t, double& kappaXY) {
  const Vec3& v = s.refVel;
  const double v2 = v.x() * v.x() + v.y() * v.y();
  if (!(v2 > 1e-18)) {
    const LocalFrame f = frameAt(c, s.refU);
    t = f.t;
    kappaXY = f.kappaXY;
    return;
  }
  const double inv = 1.0 / std::sqrt(v2);
  t = Vec3(v.x() * inv, v.y() * inv, 0.0);
  kappaXY = (v.x() * s.refAcc.y() - v.y() * s.refAcc.x()) * (inv * inv * inv);
}

// Only the unit tangent of referenceFrame().
inline Vec3 referenceTangent(const SampleState& s, const geo::Curve& c) {
  const double v2 = s.refVel.squaredNorm();
  if (!(v2 > 1e-18)) return c.tangent(s.refU);
  return s.refVel * (1.0 / std::sqrt(v2));
}

// The signed estimate of an error vector v (tool -> path) whose foot point has the
// unit tangent t (SPEC section 9, the same rule simulation.cpp uses for the real
// error): eps = +-|v|, negative when v points to the right of travel in XY
// (v . n_xy < 0); dir = v / eps, the unit vector along which a correction of eps
// moves the tool onto the path, so eps * dir = v. When v vanishes, dir is the XY
// left normal (or any normal of a vertical tangent). Used by the vector models
// (vector_estimate, parametric) in 2-D and 3-D.
inline ContourEstimate alongVector(const Vec3& v, const Vec3& t) {
  ContourEstimate out;
  const Vec3 n = leftNormalXY(t);
  const double len = v.norm();
  const double eps = v.dot(n) < 0 ? -len : len;
  out.eps = eps;
  out.vec = v;
  if (len > 0) {
    out.dir = v * (1.0 / eps);  // one division, off the critical path of eps
  } else {
    const double nn = n.norm();
    out.dir = nn > 0 ? Vec3(n / nn) : Vec3(t.unitOrthogonal());
  }
  return out;
}

// The tangent-type models (tangent, knot_point): the tracking error e' measured
// from the tool to a point of a line with unit direction t.
//  - 2 axes: eps = e' . n with n the left normal, dir = n = (-sin theta, cos theta)
//    exactly (seed 001 eq 9 and Table 1), vec = eps n (t must be a unit vector in
//    XY: every caller normalises it);
//  - 3 axes: the part of e' across the line, e' - (e'.t) t, by the vector rule.
// The 2-D case is kept apart and tiny so that it inlines into the models' loops.
inline ContourEstimate acrossLine2D(const Vec3& e, const Vec3& t) {
  ContourEstimate out;
  const double nx = -t.y(), ny = t.x();
  const double eps = e.x() * nx + e.y() * ny;
  out.eps = eps;
  out.dir = Vec3(nx, ny, 0.0);
  out.vec = Vec3(eps * nx, eps * ny, 0.0);
  return out;
}
inline ContourEstimate acrossLine(const Vec3& e, const Vec3& t, int naxes) {
  if (naxes >= 3) return alongVector(e - e.dot(t) * t, t);
  return acrossLine2D(e, t);
}

}  // namespace cl::est
