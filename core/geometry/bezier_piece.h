// One (rational) Bezier piece in homogeneous form: control points
// (w x, w y, w z, w), degree p, parameter t in [0, 1]. Bezier curves, B-splines
// and NURBS are all stored as sequences of such pieces (see spline_curve.h).
#pragma once

#include <Eigen/Core>

#include "geometry/curve.h"

namespace cl::geo::detail {

using Vec4 = Eigen::Vector4d;

// Highest degree a piece may have (a Bezier curve of 64 control points).
inline constexpr int kMaxBezierDegree = 63;

// de Casteljau in homogeneous space, then the quotient rule for the derivatives
// (with respect to t). d1/d2 may be null.
void bezierEval(const Vec4* cp, int p, double t, Vec3& pt, Vec3* d1, Vec3* d2);
Vec3 bezierPoint(const Vec4* cp, int p, double t);

// Splits the piece at t into two pieces of the same degree.
void bezierSplit(const Vec4* cp, int p, double t, Vec4* left, Vec4* right);

struct PieceHit {
  double t = 0.0;
  Vec3 point = Vec3::Zero();
  double distance = 0.0;
};

// The exact minimum of |C(t) - q| over t in [0, 1].
//
// With D(t) = P(t) - q w(t) (homogeneous numerator minus q times the weight),
// C - q = D / w and d/dt |C - q|^2 / 2 = N(t) / w^3 with the polynomial
//   N = (D . D') w - |D|^2 w'            (N = D . D' when all weights are 1),
// which is the contour-error condition (C - q) . C' = 0 of seed 002 eq 4 with its
// positive denominator removed. N is built in Bernstein form from the control
// points. By the variation-diminishing property of the Bernstein basis, an
// interval whose coefficients do not change sign has no root, and one sign change
// means exactly one root. Intervals with more changes are halved (de Casteljau)
// until each holds at most one; a change from - to + is a minimum of the distance
// and is solved by bracketed Newton. Coefficients within rounding noise of zero
// count as either sign, so a piece that is a circle about q (N = 0 exactly: every
// point is nearest) ends at once. Candidates are these minima and the ends.
PieceHit bezierNearest(const Vec4* cp, int p, bool rational, const Vec3& q);

}  // namespace cl::geo::detail
