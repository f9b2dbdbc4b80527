// Factories of Bezier curves, B-splines and NURBS: validation, then conversion of
// every knot span into a Bezier piece.
#include <cmath>

#include "geometry/curves.h"
#include "geometry/numeric.h"
#include "geometry/spline_curve.h"

namespace cl::geo {

namespace {

using detail::num;
using detail::Vec4;

constexpr int kMaxSplineDegree = 10;

void checkPoints(const std::vector<Vec3>& pts) {
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!pts[i].allFinite())
      throw GeometryError("points[" + std::to_string(i) + "] must be finite", "points", static_cast<int>(i));
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (pts[i] != pts[0]) return;
  throw GeometryError("points all coincide: the curve has zero length", "points");
}

// Blossom f(args[0], ..., args[p-1]) of the B-spline on span k (U[k] < U[k+1]),
// by de Boor's triangle with argument args[r-1] on level r. The Bezier control
// points of the span [a, b] are f(a, ..., a, b, ..., b) (p - j a's, j b's).
Vec4 blossom(const std::vector<Vec4>& P, const std::vector<double>& U, int k, int p, const double* args) {
  Vec4 d[kMaxSplineDegree + 1];
  for (int j = 0; j <= p; ++j) d[j] = P[static_cast<std::size_t>(k - p + j)];
  for (int r = 1; r <= p; ++r) {
    for (int j = p; j >= r; --j) {
      std::size_t i = static_cast<std::size_t>(k - p + j);
      double lo = U[i], hi = U[i + static_cast<std::size_t>(p - r + 1)];
      double alpha = (args[r - 1] - lo) / (hi - lo);
      d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
    }
  }
  return d[p];
}

std::unique_ptr<Curve> buildSpline(std::string kind, int p, const std::vector<Vec3>& pts,
                                   const std::vector<double>* weights, const std::vector<double>& knotsIn) {
  if (p < 1 || p > kMaxSplineDegree)
    throw GeometryError("degree must be between 1 and " + std::to_string(kMaxSplineDegree) + " (got " +
                            std::to_string(p) + ")",
                        "degree");
  std::size_t n = pts.size();
  if (n < static_cast<std::size_t>(p) + 1)
    throw GeometryError("points: degree " + std::to_string(p) + " needs at least " + std::to_string(p + 1) +
                            " points (got " + std::to_string(n) + ")",
                        "points");
  checkPoints(pts);
  bool rational = false;
  if (weights) {
    if (weights->size() != n)
      throw GeometryError("weights has " + std::to_string(weights->size()) + " values; it needs one per point (" +
                              std::to_string(n) + ")",
                          "weights");
    for (std::size_t i = 0; i < n; ++i) {
      double w = (*weights)[i];
      if (!(std::isfinite(w) && w > 0.0))
        throw GeometryError("weights[" + std::to_string(i) + "] = " + num(w) + " must be > 0", "weights",
                            static_cast<int>(i));
      rational = rational || w != (*weights)[0];
    }
  }
  std::vector<double> U = knotsIn;
  std::size_t m = n + static_cast<std::size_t>(p) + 1;
  if (U.empty()) {  // clamped uniform: p + 1 zeros, uniform interior, p + 1 ones
    U.assign(m, 0.0);
    std::size_t spans = n - static_cast<std::size_t>(p);
    for (std::size_t i = 0; i < m; ++i) {
      if (i <= static_cast<std::size_t>(p)) U[i] = 0.0;
      else if (i >= n) U[i] = 1.0;
      else U[i] = static_cast<double>(i - static_cast<std::size_t>(p)) / static_cast<double>(spans);
    }
  }
  if (U.size() != m)
    throw GeometryError("knots has " + std::to_string(U.size()) + " values; degree " + std::to_string(p) + " with " +
                            std::to_string(n) + " points needs " + std::to_string(m),
                        "knots");
  for (std::size_t i = 0; i < m; ++i) {
    if (!std::isfinite(U[i]))
      throw GeometryError("knots[" + std::to_string(i) + "] must be finite", "knots", static_cast<int>(i));
    if (i > 0 && U[i] < U[i - 1])
      throw GeometryError("knots must be non-decreasing: knots[" + std::to_string(i) + "] = " + num(U[i]) +
                              " is less than knots[" + std::to_string(i - 1) + "] = " + num(U[i - 1]),
                          "knots", static_cast<int>(i));
  }
  double ua = U[static_cast<std::size_t>(p)], ub = U[n];
  if (!(ub > ua))
    throw GeometryError("knots give an empty domain: knots[" + std::to_string(p) + "] = knots[" + std::to_string(n) +
                            "] = " + num(ua),
                        "knots");
  // A knot inside the domain repeated more than p times would break the curve.
  for (std::size_t i = static_cast<std::size_t>(p) + 1; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && U[j + 1] == U[i]) ++j;
    if (j - i + 1 > static_cast<std::size_t>(p))
      throw GeometryError("knots[" + std::to_string(i) + "] = " + num(U[i]) + " is repeated " +
                              std::to_string(j - i + 1) + " times; degree " + std::to_string(p) +
                              " allows at most " + std::to_string(p) + " inside the domain",
                          "knots", static_cast<int>(i));
    i = j + 1;
  }

  std::vector<Vec4> P(n);
  for (std::size_t i = 0; i < n; ++i) {
    double w = weights ? (*weights)[i] : 1.0;
    P[i] << w * pts[i], w;
  }
  std::vector<double> breaks;
  std::vector<Vec4> cp;
  double args[kMaxSplineDegree];
  for (std::size_t k = static_cast<std::size_t>(p); k < n; ++k) {
    if (!(U[k + 1] > U[k])) continue;
    if (breaks.empty()) breaks.push_back(U[k]);
    for (int j = 0; j <= p; ++j) {
      for (int r = 0; r < p; ++r) args[r] = r < p - j ? U[k] : U[k + 1];
      cp.push_back(blossom(P, U, static_cast<int>(k), p, args));
    }
    breaks.push_back(U[k + 1]);
  }
  return detail::makeSplineCurve(std::move(kind), p, rational, std::move(breaks), std::move(cp));
}

}  // namespace

std::unique_ptr<Curve> makeBezier(const std::vector<Vec3>& points) {
  if (points.size() < 2)
    throw GeometryError("points: a Bezier curve needs at least 2 points (got " + std::to_string(points.size()) + ")",
                        "points");
  if (points.size() > static_cast<std::size_t>(detail::kMaxBezierDegree) + 1)
    throw GeometryError("points: a Bezier curve takes at most " + std::to_string(detail::kMaxBezierDegree + 1) +
                            " points (got " + std::to_string(points.size()) + ")",
                        "points");
  checkPoints(points);
  std::vector<Vec4> cp;
  for (const Vec3& x : points) cp.emplace_back(x.x(), x.y(), x.z(), 1.0);
  int p = static_cast<int>(points.size()) - 1;
  return detail::makeSplineCurve("bezier", p, false, {0.0, 1.0}, std::move(cp));
}

std::unique_ptr<Curve> makeBSpline(int degree, const std::vector<Vec3>& points, const std::vector<double>& knots) {
  return buildSpline("bspline", degree, points, nullptr, knots);
}

std::unique_ptr<Curve> makeNurbs(int degree, const std::vector<Vec3>& points, const std::vector<double>& weights,
                                 const std::vector<double>& knots) {
  return buildSpline("nurbs", degree, points, &weights, knots);
}

}  // namespace cl::geo
