// Small numerical tools shared by the curve implementations: a safeguarded
// Newton root finder, Gauss-Legendre rules, and the "best candidate" bookkeeping
// of the nearest-point searches.
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "geometry/curve.h"

namespace cl::geo::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

// Root of f on [a, b] where f(a) and f(b) have opposite signs (or one is zero).
// `f(x, d)` returns f(x) and stores f'(x) in d. Newton steps are taken while they
// stay inside the shrinking bracket and shrink it fast enough; otherwise the step
// is a bisection (seed 002: "Newton-Raphson combined with bisection" for eq 4).
// Always terminates; the result lies in [a, b]. `x0` is the first guess (the
// midpoint when outside (a, b)).
template <class F>
double solveBracketed(F&& f, double a, double b, double fa, double fb, double x0 = kInf) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  // Orient so that f(lo) < 0 < f(hi).
  double lo = a, hi = b;
  if (fa > 0.0) std::swap(lo, hi);
  double x = (x0 - a) * (x0 - b) < 0.0 ? x0 : 0.5 * (a + b);
  double dxOld = std::fabs(b - a), dx = dxOld;
  double d = 0.0;
  double fx = f(x, d);
  for (int it = 0; it < 200; ++it) {
    if (fx == 0.0) return x;
    if (fx < 0.0) lo = x;
    else hi = x;
    double tol = 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(x) + 1e-300;
    if (std::fabs(hi - lo) <= tol) return x;
    double xn = d != 0.0 ? x - fx / d : std::numeric_limits<double>::quiet_NaN();
    // A Newton step below the resolution of x: converged (the step may touch the
    // bracket end it came from, so do not require it to be strictly inside).
    if (std::isfinite(xn) && std::fabs(xn - x) <= tol) return x;
    bool good = std::isfinite(xn) && (xn - lo) * (xn - hi) < 0.0 && std::fabs(xn - x) <= 0.5 * dxOld;
    if (!good) xn = 0.5 * (lo + hi);
    dxOld = dx;
    dx = std::fabs(xn - x);
    x = xn;
    fx = f(x, d);
  }
  return x;
}

// Gauss-Legendre nodes and weights on [-1, 1], computed once by Newton on the
// Legendre polynomial (n = 16 is exact for polynomials of degree 31).
struct GaussRule {
  std::span<const double> x;
  std::span<const double> w;
};
const GaussRule& gauss16();
const GaussRule& gauss8();

// Integral of f over [a, b] with a Gauss rule.
template <class F>
double integrate(const GaussRule& g, F&& f, double a, double b) {
  double h = 0.5 * (b - a), m = 0.5 * (a + b), s = 0.0;
  for (std::size_t i = 0; i < g.x.size(); ++i) s += g.w[i] * f(m + h * g.x[i]);
  return s * h;
}

// The running best answer of a nearest-point search. Among exactly equal
// distances the parameter closer to `pref` wins, so a tracked search keeps to
// the branch it follows (full circles run several times, the seam of a closed
// curve) while an untracked search prefers the smallest parameter.
struct Best {
  Nearest n{0.0, Vec3::Zero(), kInf};
  double pref = 0.0;

  explicit Best(double preferred) : pref(preferred) {}
  bool offer(double u, const Vec3& p, double dist) {
    if (dist < n.distance || (dist == n.distance && std::fabs(u - pref) < std::fabs(n.u - pref))) {
      n.u = u;
      n.point = p;
      n.distance = dist;
      return true;
    }
    return false;
  }
  bool offer(double u, const Vec3& p, const Vec3& q) { return offer(u, p, (p - q).norm()); }
  bool offer(const Nearest& c) { return offer(c.u, c.point, c.distance); }
};

// A number for messages: shortest form with up to 6 significant digits ("0.5", "1e-07").
std::string num(double v);

// Drawing polyline of `c` within `tol` mm: `perCut` intervals between consecutive
// `cuts` (sorted parameters including both ends), halved where needed.
std::vector<Vec3> adaptivePolyline(const Curve& c, double tol, const std::vector<double>& cuts, int perCut);

// Sets lo/hi to the box of the given points.
void boxOf(std::span<const Vec3> pts, Vec3& lo, Vec3& hi);

}  // namespace cl::geo::detail
