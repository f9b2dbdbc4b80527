// Helpers of the Curve base class, built on eval().
#include "geometry/curve.h"

#include "geometry/numeric.h"

#include <algorithm>
#include <cmath>

namespace cl::geo {

namespace {

// Below this speed (mm per unit of u) the first derivative is treated as zero and
// the direction is taken from the second derivative (the limit of the tangent at a
// stationary point, e.g. the involute's start on its base circle).
constexpr double kStationary = 1e-14;

}  // namespace

Vec3 Curve::tangent(double u) const {
  Vec3 p, d1, d2;
  eval(u, p, d1, d2);
  double n1 = d1.norm();
  if (n1 > kStationary) return d1 / n1;
  double n2 = d2.norm();
  if (n2 > kStationary) return d2 / n2;
  return Vec3::Zero();
}

double Curve::curvature(double u) const {
  Vec3 p, d1, d2;
  eval(u, p, d1, d2);
  double s = d1.norm();
  if (!(s > kStationary)) return 0.0;  // undefined at a stationary point; 0 by convention
  return d1.cross(d2).norm() / (s * s * s);
}

double Curve::signedCurvatureXY(double u) const {
  Vec3 p, d1, d2;
  eval(u, p, d1, d2);
  double s2 = d1.x() * d1.x() + d1.y() * d1.y();
  if (!(s2 > kStationary * kStationary)) return 0.0;
  return (d1.x() * d2.y() - d1.y() * d2.x()) / (s2 * std::sqrt(s2));
}

std::vector<Vec3> Curve::polyline(double tol) const {
  std::vector<double> cuts{u0()};
  for (double c : corners())
    if (c > cuts.back() && c < u1()) cuts.push_back(c);
  if (u1() > cuts.back()) cuts.push_back(u1());
  return detail::adaptivePolyline(*this, tol, cuts, 16);
}

namespace detail {

// Start from `perCut` intervals between consecutive cuts, then halve an interval
// while its midpoint or quarter points are farther than `tol` from the chord.
std::vector<Vec3> adaptivePolyline(const Curve& c, double tol, const std::vector<double>& cuts, int perCut) {
  if (!(tol > 0.0)) tol = 1e-3;
  std::vector<Vec3> out{c.point(cuts.front())};
  auto chordDev = [](const Vec3& a, const Vec3& b, const Vec3& m) {
    Vec3 d = b - a;
    double l2 = d.squaredNorm();
    if (l2 == 0.0) return (m - a).norm();
    double t = std::clamp((m - a).dot(d) / l2, 0.0, 1.0);
    return (a + t * d - m).norm();
  };
  struct Span {
    double a, b;
    Vec3 pa, pb;
    int depth;
  };
  std::vector<Span> stack;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    double a = cuts[k], b = cuts[k + 1];
    Vec3 pa = c.point(a);
    std::vector<Span> first;
    for (int i = 0; i < perCut; ++i) {
      double ua = i == 0 ? a : a + (b - a) * i / perCut;
      double ub = i + 1 == perCut ? b : a + (b - a) * (i + 1) / perCut;
      Vec3 pb = c.point(ub);
      first.push_back({ua, ub, pa, pb, 0});
      pa = pb;
    }
    // Pushed in reverse so that spans are emitted in order.
    for (auto it = first.rbegin(); it != first.rend(); ++it) stack.push_back(*it);
    while (!stack.empty()) {
      Span s = stack.back();
      stack.pop_back();
      double m = 0.5 * (s.a + s.b);
      Vec3 pm = c.point(m);
      double dev = std::max({chordDev(s.pa, s.pb, pm), chordDev(s.pa, s.pb, c.point(0.5 * (s.a + m))),
                             chordDev(s.pa, s.pb, c.point(0.5 * (m + s.b)))});
      if (dev > tol && s.depth < 24) {
        stack.push_back({m, s.b, pm, s.pb, s.depth + 1});
        stack.push_back({s.a, m, s.pa, pm, s.depth + 1});
      } else {
        out.push_back(s.pb);
      }
    }
  }
  return out;
}

}  // namespace detail

}  // namespace cl::geo
