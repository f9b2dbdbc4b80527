#include "analysis/min_zone.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace cl::analysis {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// Angle of b counted counter-clockwise from a, in [0, 2 pi).
double ccwFrom(double a, double b) {
  double d = std::fmod(b - a, kTwoPi);
  return d < 0 ? d + kTwoPi : d;
}

struct Chebyshev {
  double a = 0, dx = 0, dy = 0, h = 0;
  bool ok = false;
};

// Exact discrete Chebyshev fit of r by a + dx cos(phi) + dy sin(phi) (single-point
// exchange). `ref` holds 4 indices sorted by angle; it is updated in place.
Chebyshev exchange(const std::vector<double>& r, const std::vector<double>& cs, const std::vector<double>& sn,
                   std::size_t ref[4], int& steps) {
  // Angles only of the points the exchange looks at.
  auto phi = [&](std::size_t i) { return std::atan2(sn[i], cs[i]); };
  const std::size_t n = r.size();
  Chebyshev c;
  double lastH = -1;
  for (int it = 0; it < 200; ++it) {
    Eigen::Matrix4d A;
    Eigen::Vector4d b;
    for (int j = 0; j < 4; ++j) {
      const std::size_t i = ref[j];
      // r_i - (a + dx cos + dy sin) = (-1)^j h
      A.row(j) << 1.0, cs[i], sn[i], (j % 2 == 0 ? 1.0 : -1.0);
      b[j] = r[i];
    }
    Eigen::FullPivLU<Eigen::Matrix4d> lu(A);
    if (lu.rank() < 4) return c;
    const Eigen::Vector4d s = lu.solve(b);
    c.a = s[0];
    c.dx = s[1];
    c.dy = s[2];
    c.h = s[3];
    c.ok = true;
    ++steps;
    // The point of largest deviation from the levelled fit.
    double worst = -1;
    std::size_t k = 0;
    double ek = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double e = r[i] - (c.a + c.dx * cs[i] + c.dy * sn[i]);
      if (std::fabs(e) > worst) {
        worst = std::fabs(e);
        k = i;
        ek = e;
      }
    }
    if (worst <= std::fabs(c.h) * (1 + 1e-12) + 1e-15) return c;
    // The levelled deviation grows at every exchange in exact arithmetic; once it
    // stops growing the exchange only cycles through rounding-level ties.
    if (std::fabs(c.h) <= lastH) return c;
    lastH = std::fabs(c.h);
    // k lies between two neighbouring reference points (cyclically); it replaces the
    // one whose deviation has its sign, so that the signs still alternate.
    int j = 3;
    for (int q = 0; q < 4; ++q) {
      const int nq = (q + 1) % 4;
      if (ccwFrom(phi(ref[q]), phi(k)) < ccwFrom(phi(ref[q]), phi(ref[nq]))) {
        j = q;
        break;
      }
    }
    const int nj = (j + 1) % 4;
    const double sj = (j % 2 == 0 ? 1.0 : -1.0) * c.h;
    if ((sj > 0) == (ek > 0)) ref[j] = k;
    else ref[nj] = k;
  }
  return c;
}

}  // namespace

MinZoneCircle minZoneCircle(const double* x, const double* y, std::size_t n, double cx0, double cy0) {
  MinZoneCircle out;
  if (n < 4) return out;
  double cx = cx0, cy = cy0;
  std::vector<double> r(n), cs(n), sn(n);
  std::size_t ref[4] = {0, 0, 0, 0};
  bool haveRef = false;
  double scale = 0, lastStep = INFINITY;
  for (int outer = 0; outer < 50; ++outer) {
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = x[i] - cx, dy = y[i] - cy;
      r[i] = std::sqrt(dx * dx + dy * dy);
      cs[i] = r[i] > 0 ? dx / r[i] : 1.0;
      sn[i] = r[i] > 0 ? dy / r[i] : 0.0;
    }
    if (!haveRef) {
      // Start from the points nearest to 0, 90, 180 and 270 degrees.
      double best[4] = {-INFINITY, -INFINITY, -INFINITY, -INFINITY};
      for (std::size_t i = 0; i < n; ++i) {
        scale = std::max(scale, r[i]);
        const double v[4] = {cs[i], sn[i], -cs[i], -sn[i]};
        for (int q = 0; q < 4; ++q)
          if (v[q] > best[q]) {
            best[q] = v[q];
            ref[q] = i;
          }
      }
      haveRef = true;
      if (ref[0] == ref[1] || ref[1] == ref[2] || ref[2] == ref[3] || ref[3] == ref[0]) return out;
    }
    // Keep the reference sorted by angle as seen from the current centre.
    std::sort(ref, ref + 4, [&](std::size_t a, std::size_t b) {
      return std::atan2(sn[a], cs[a]) < std::atan2(sn[b], cs[b]);
    });
    const Chebyshev c = exchange(r, cs, sn, ref, out.iterations);
    if (!c.ok) return out;
    cx += c.dx;
    cy += c.dy;
    // After a step d the linearisation leaves O(|d|^2 / R): a step below 1e-12 R
    // leaves nothing a double can hold. Steps that stop shrinking are rounding noise.
    const double step = std::hypot(c.dx, c.dy);
    if (step <= 1e-12 * std::max(scale, 1.0) || (outer > 2 && step >= lastStep)) break;
    lastStep = step;
  }
  double rin = INFINITY, rout = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const double ri = std::hypot(x[i] - cx, y[i] - cy);
    rin = std::min(rin, ri);
    rout = std::max(rout, ri);
  }
  out.cx = cx;
  out.cy = cy;
  out.rIn = rin;
  out.rOut = rout;
  for (int j = 0; j < 4; ++j) out.support[j] = ref[j];
  out.ok = true;
  return out;
}

}  // namespace cl::analysis
