#include "analysis/circle_fit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cl::analysis {

std::optional<Circle2> fitCircle(const double* x, const double* y, std::size_t n) {
  if (n < 3) return std::nullopt;
  // Centre the data first: the normal equations of raw coordinates far from the
  // origin lose most of their digits.
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  // The normal equations of the rows (u, v, 1) -> -(u^2 + v^2), accumulated as their
  // nine distinct sums (a 3x3 outer product per sample would form 18).
  double suu = 0, suv = 0, svv = 0, su = 0, sv = 0, bu = 0, bv = 0, b1 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = x[i] - mx, v = y[i] - my, w = u * u + v * v;
    suu += u * u;
    suv += u * v;
    svv += v * v;
    su += u;
    sv += v;
    bu += u * w;
    bv += v * w;
    b1 += w;
  }
  Eigen::Matrix3d A;
  A << suu, suv, su, suv, svv, sv, su, sv, static_cast<double>(n);
  const Eigen::Vector3d b(-bu, -bv, -b1);
  Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
  lu.setThreshold(1e-12);
  if (lu.rank() < 3) return std::nullopt;
  const Eigen::Vector3d s = lu.solve(b);  // D, E, F of x^2 + y^2 + D x + E y + F = 0
  const double cu = -s[0] / 2, cv = -s[1] / 2;
  const double r2 = cu * cu + cv * cv - s[2];
  if (!(r2 > 0)) return std::nullopt;
  return Circle2{cu + mx, cv + my, std::sqrt(r2)};
}

std::optional<Circle2> nominalCircle(const Json& path, const std::vector<geo::Vec3>& reference) {
  if (path.is_object()) {
    const std::string type = path.value("type", std::string());
    if ((type == "circle" || type == "arc") && path.contains("center") && path["center"].is_array() &&
        path["center"].size() >= 2 && path.contains("radius") && path["radius"].is_number()) {
      return Circle2{path["center"][0].get<double>(), path["center"][1].get<double>(),
                     path["radius"].get<double>()};
    }
  }
  const std::size_t n = reference.size();
  if (n < 8) return std::nullopt;
  std::vector<double> xs(n), ys(n);
  for (std::size_t i = 0; i < n; ++i) {
    xs[i] = reference[i].x();
    ys[i] = reference[i].y();
  }
  auto c = fitCircle(xs.data(), ys.data(), n);
  if (!c) return std::nullopt;
  // Really a circle: every point on it, and at least a quarter turn swept.
  double swept = 0, prev = std::atan2(ys[0] - c->cy, xs[0] - c->cx);
  for (std::size_t i = 0; i < n; ++i) {
    if (std::fabs(std::hypot(xs[i] - c->cx, ys[i] - c->cy) - c->r) > 1e-6 * c->r) return std::nullopt;
    const double a = std::atan2(ys[i] - c->cy, xs[i] - c->cx);
    double d = a - prev;
    if (d > std::numbers::pi) d -= 2 * std::numbers::pi;
    if (d < -std::numbers::pi) d += 2 * std::numbers::pi;
    swept += d;
    prev = a;
  }
  if (std::fabs(swept) < std::numbers::pi / 2) return std::nullopt;
  return c;
}

BallbarData ballbar(const Circle2& nominal, const double* x, const double* y, std::size_t n) {
  BallbarData out;
  out.fig.nominal = nominal;
  out.angleDeg.resize(n);
  out.deviation.resize(n);
  double fmax = -INFINITY, fmin = INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - nominal.cx, dy = y[i] - nominal.cy;
    double a = std::atan2(dy, dx) * 180.0 / std::numbers::pi;
    if (a < 0) a += 360.0;
    out.angleDeg[i] = a;
    const double dev = std::sqrt(dx * dx + dy * dy) - nominal.r;
    out.deviation[i] = dev;
    fmax = std::max(fmax, dev);
    fmin = std::min(fmin, dev);
  }
  if (n == 0) return out;
  out.fig.radialDevMax = fmax;
  out.fig.radialDevMin = fmin;
  out.fig.radialRange = fmax - fmin;
  if (auto lsq = fitCircle(x, y, n)) {
    out.fig.lsq = *lsq;
    double rmax = -INFINITY, rmin = INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
      const double ex = x[i] - lsq->cx, ey = y[i] - lsq->cy;
      const double r = std::sqrt(ex * ex + ey * ey);
      rmax = std::max(rmax, r);
      rmin = std::min(rmin, r);
    }
    out.fig.circularDeviation = rmax - rmin;
    out.fig.centreOffset = std::hypot(lsq->cx - nominal.cx, lsq->cy - nominal.cy);
  } else {
    out.fig.lsq = nominal;
    out.fig.circularDeviation = out.fig.radialRange;
  }
  return out;
}

}  // namespace cl::analysis
