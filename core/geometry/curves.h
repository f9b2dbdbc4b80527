// Factories for every path type. Each throws GeometryError on degenerate input.
// The parameter u of each type is documented at its factory (and in
// docs/geometry.md); it always increases in the direction of travel.
#pragma once

#include <memory>
#include <vector>

#include "geometry/curve.h"

namespace cl::geo {

// u in [0, 1]: p = from + u (to - from).
std::unique_ptr<Curve> makeLine(const Vec3& from, const Vec3& to);

// Circular arc, full circle (|sweep| = 2*pi*turns) or helix, in the plane spanned by
// the orthonormal axes e1, e2 (e.g. X, Y for G17; Z, X for G18; Y, Z for G19):
//   p(phi) = center + R (cos phi e1 + sin phi e2) + rise * (phi - start) / sweep * (e1 x e2)
// for phi from `start` to `start + sweep` (sweep > 0 is counter-clockwise about e1 x e2).
// u is the angle travelled: u in [0, |sweep|], phi = start + sign(sweep) u; the
// rise is linear in u. kind() is "helix" when rise != 0, else "arc".
// With endRadius > 0 and != radius the radius changes linearly with u from
// `radius` to `endRadius` (the spiral LinuxCNC cuts for an I/J/K arc whose end is
// not exactly on the circle); kind() is then "spiral", with exact arc length and
// nearest point (core/geometry/spiral.cpp).
struct ArcSpec {
  Vec3 center = Vec3::Zero();
  Vec3 e1 = Vec3::UnitX();
  Vec3 e2 = Vec3::UnitY();
  double radius = 1.0;
  double start = 0.0;  // rad
  double sweep = 0.0;  // rad, signed, nonzero
  double rise = 0.0;   // mm along e1 x e2 over the whole sweep (helix)
  double endRadius = 0.0;  // mm at the end; 0 = radius (a circle)
};
std::unique_ptr<Curve> makeArc(const ArcSpec& spec);

// y = a (x - h)^2 + k for x from xFrom to xTo (either order: travel goes from xFrom to xTo).
// u = sigma x with sigma = sign(xTo - xFrom): u in [sigma xFrom, sigma xTo] (u = x when xFrom < xTo).
std::unique_ptr<Curve> makeParabola(double a, double h, double k, double xFrom, double xTo);

// Involute of the circle of radius `baseRadius` about `center`, roll angle from
// `fromRad` to `toRad` (both >= 0):  p = c + r (cos t + t sin t, sin t - t cos t).
// u = sigma t with sigma = sign(toRad - fromRad) (u is the roll angle when from < to).
std::unique_ptr<Curve> makeInvolute(const Vec3& center, double baseRadius, double fromRad, double toRad);
// The same involute turned by `rotationRad` (counter-clockwise) about `center`.
std::unique_ptr<Curve> makeInvolute(const Vec3& center, double baseRadius, double fromRad, double toRad,
                                    double rotationRad);

// Bezier curve of any degree (1 <= points.size() - 1 <= 63), u in [0, 1].
std::unique_ptr<Curve> makeBezier(const std::vector<Vec3>& points);

// B-spline of the given degree; `knots` empty = clamped uniform. Knots must be
// non-decreasing with size = points + degree + 1. Degree 1..10; a knot inside
// the domain may repeat at most `degree` times. u runs over the knot domain
// [knots[degree], knots[points]] ([0, 1] for the default knots).
std::unique_ptr<Curve> makeBSpline(int degree, const std::vector<Vec3>& points,
                                   const std::vector<double>& knots = {});

// NURBS: weights > 0, one per point; same knot rules as makeBSpline.
std::unique_ptr<Curve> makeNurbs(int degree, const std::vector<Vec3>& points,
                                 const std::vector<double>& weights, const std::vector<double>& knots);

// Straight segments with sharp corners through >= 2 points (repeated points are an error).
// u in [0, N] for N segments; segment i is u in [i, i + 1].
std::unique_ptr<Curve> makePolyline(const std::vector<Vec3>& points);

// Pieces joined end to start; a gap larger than `gapTol` (mm) is a GeometryError
// naming the joint (key "segments", index of the later piece). Parameter: piece i
// covers u in [i, i + 1]. `info` is empty or one entry per piece.
std::unique_ptr<Curve> makeComposite(std::vector<std::unique_ptr<Curve>> pieces,
                                     std::vector<SegmentInfo> info = {}, double gapTol = 1e-6);

}  // namespace cl::geo
