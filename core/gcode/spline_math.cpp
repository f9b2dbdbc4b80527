#include "gcode/spline_math.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>

namespace cl::gcode {

namespace {

int ncp(const Spline& s) { return static_cast<int>(s.points.size()); }

// Knot span index k with knots[k] <= t < knots[k + 1], clamped to [p, n - 1]
// (n = number of control points) so the end of the domain uses the last span.
int findSpan(const std::vector<double>& U, int p, int n, double t) {
  if (t >= U[static_cast<std::size_t>(n)]) {
    int k = n - 1;
    while (k > p && U[static_cast<std::size_t>(k)] >= U[static_cast<std::size_t>(k + 1)]) --k;
    return k;
  }
  if (t <= U[static_cast<std::size_t>(p)]) {
    int k = p;
    while (k < n - 1 && U[static_cast<std::size_t>(k + 1)] <= t) ++k;
    return k;
  }
  auto it = std::upper_bound(U.begin() + p, U.begin() + n + 1, t);
  return static_cast<int>(it - U.begin()) - 1;
}

// The p + 1 basis functions that are non-zero on span k, at t (Cox-de Boor,
// built up degree by degree).
void basis(const std::vector<double>& U, int p, int k, double t, double* N) {
  std::array<double, kMaxSplineDegree + 2> left{}, right{};
  N[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[static_cast<std::size_t>(j)] = t - U[static_cast<std::size_t>(k + 1 - j)];
    right[static_cast<std::size_t>(j)] = U[static_cast<std::size_t>(k + j)] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      double den = right[static_cast<std::size_t>(r + 1)] + left[static_cast<std::size_t>(j - r)];
      double tmp = den != 0.0 ? N[r] / den : 0.0;
      N[r] = saved + right[static_cast<std::size_t>(r + 1)] * tmp;
      saved = left[static_cast<std::size_t>(j - r)] * tmp;
    }
    N[j] = saved;
  }
}

}  // namespace

std::string checkSpline(const Spline& s) {
  int p = s.degree, n = ncp(s);
  if (p < 1 || p > kMaxSplineDegree)
    return "spline degree " + std::to_string(p) + " is outside 1 to " + std::to_string(kMaxSplineDegree);
  if (n < p + 1) return "a degree-" + std::to_string(p) + " spline needs at least " + std::to_string(p + 1) +
                        " control points, it has " + std::to_string(n);
  if (static_cast<int>(s.knots.size()) != n + p + 1)
    return "the knot vector has " + std::to_string(s.knots.size()) + " knots, expected " +
           std::to_string(n + p + 1) + " (control points + degree + 1)";
  for (std::size_t i = 1; i < s.knots.size(); ++i)
    if (!(s.knots[i] >= s.knots[i - 1])) return "the knots decrease at knot " + std::to_string(i);
  if (!(s.knots[static_cast<std::size_t>(p)] < s.knots[static_cast<std::size_t>(n)]))
    return "the knot vector leaves an empty parameter range";
  if (!s.weights.empty()) {
    if (static_cast<int>(s.weights.size()) != n) return "the number of weights differs from the control points";
    for (double w : s.weights)
      if (!(w > 0.0)) return "spline weights must be positive";
  }
  for (const Vec3& q : s.points)
    if (!q.allFinite()) return "a control point is not finite";
  return {};
}

double splineT0(const Spline& s) { return s.knots[static_cast<std::size_t>(s.degree)]; }
double splineT1(const Spline& s) { return s.knots[static_cast<std::size_t>(ncp(s))]; }

Vec3 splinePoint(const Spline& s, double t) {
  int p = s.degree, n = ncp(s);
  int k = findSpan(s.knots, p, n, t);
  std::array<double, kMaxSplineDegree + 1> N{};
  basis(s.knots, p, k, t, N.data());
  Eigen::Vector4d h = Eigen::Vector4d::Zero();
  for (int j = 0; j <= p; ++j) {
    std::size_t i = static_cast<std::size_t>(k - p + j);
    double w = s.weights.empty() ? 1.0 : s.weights[i];
    h.head<3>() += N[static_cast<std::size_t>(j)] * w * s.points[i];
    h[3] += N[static_cast<std::size_t>(j)] * w;
  }
  return h.head<3>() / h[3];
}

void sampleSpline(const Spline& s, int perSpan, std::vector<Vec3>& out) {
  int p = s.degree, n = ncp(s);
  out.push_back(splinePoint(s, splineT0(s)));
  for (int k = p; k < n; ++k) {
    double a = s.knots[static_cast<std::size_t>(k)], b = s.knots[static_cast<std::size_t>(k + 1)];
    if (!(b > a)) continue;
    for (int i = 1; i <= perSpan; ++i) out.push_back(splinePoint(s, a + (b - a) * i / perSpan));
  }
}

double splineLength(const Spline& s) {
  // Chord sums converge as h^2; one Richardson step removes that term.
  auto chords = [&](int per) {
    std::vector<Vec3> pts;
    sampleSpline(s, per, pts);
    double L = 0.0;
    for (std::size_t i = 1; i < pts.size(); ++i) L += (pts[i] - pts[i - 1]).norm();
    return L;
  };
  double coarse = chords(64), fine = chords(128);
  return fine + (fine - coarse) / 3.0;
}

Spline interpolateSpline(const std::vector<Vec3>& Q) {
  int n = static_cast<int>(Q.size());  // number of points = number of control points
  Spline s;
  s.form = Spline::Form::BSpline;
  int p = std::min(3, n - 1);
  s.degree = p;
  // Chord-length parameters.
  std::vector<double> t(static_cast<std::size_t>(n), 0.0);
  double total = 0.0;
  for (int k = 1; k < n; ++k) total += (Q[static_cast<std::size_t>(k)] - Q[static_cast<std::size_t>(k - 1)]).norm();
  for (int k = 1; k < n; ++k)
    t[static_cast<std::size_t>(k)] =
        t[static_cast<std::size_t>(k - 1)] + (Q[static_cast<std::size_t>(k)] - Q[static_cast<std::size_t>(k - 1)]).norm() / total;
  t[static_cast<std::size_t>(n - 1)] = 1.0;
  // Averaged knots: clamped ends, interior knot j+p = mean of t[j .. j+p-1].
  s.knots.assign(static_cast<std::size_t>(n + p + 1), 0.0);
  for (int j = 0; j <= p; ++j) s.knots[static_cast<std::size_t>(n + j)] = 1.0;
  for (int j = 1; j <= n - 1 - p; ++j) {
    double sum = 0.0;
    for (int i = j; i < j + p; ++i) sum += t[static_cast<std::size_t>(i)];
    s.knots[static_cast<std::size_t>(j + p)] = sum / p;
  }
  // Banded system A P = Q with A(k, i) = N_i(t_k); totally positive, so Gaussian
  // elimination without pivoting is stable and keeps the band (width 2p + 1).
  int w = 2 * p + 1;
  std::vector<double> A(static_cast<std::size_t>(n * w), 0.0);
  auto at = [&](int r, int col) -> double& { return A[static_cast<std::size_t>(r * w + (col - r + p))]; };
  std::vector<Vec3> rhs(Q);
  std::array<double, kMaxSplineDegree + 1> N{};
  for (int k = 0; k < n; ++k) {
    int span = findSpan(s.knots, p, n, t[static_cast<std::size_t>(k)]);
    basis(s.knots, p, span, t[static_cast<std::size_t>(k)], N.data());
    for (int j = 0; j <= p; ++j) {
      int col = span - p + j;
      if (col - k >= -p && col - k <= p) at(k, col) += N[static_cast<std::size_t>(j)];
    }
  }
  for (int k = 0; k < n; ++k) {
    double piv = at(k, k);
    for (int r = k + 1; r <= std::min(n - 1, k + p); ++r) {
      double f = at(r, k) / piv;
      if (f == 0.0) continue;
      for (int col = k; col <= std::min(n - 1, k + p); ++col) at(r, col) -= f * at(k, col);
      rhs[static_cast<std::size_t>(r)] -= f * rhs[static_cast<std::size_t>(k)];
    }
  }
  s.points.assign(static_cast<std::size_t>(n), Vec3::Zero());
  for (int k = n - 1; k >= 0; --k) {
    Vec3 v = rhs[static_cast<std::size_t>(k)];
    for (int col = k + 1; col <= std::min(n - 1, k + p); ++col) v -= at(k, col) * s.points[static_cast<std::size_t>(col)];
    s.points[static_cast<std::size_t>(k)] = v / at(k, k);
  }
  return s;
}

}  // namespace cl::gcode
