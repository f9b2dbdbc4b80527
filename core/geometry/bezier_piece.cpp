#include "geometry/bezier_piece.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "geometry/numeric.h"

namespace cl::geo::detail {

namespace {

constexpr int kMaxN = 2 * kMaxBezierDegree + 2;  // coefficients of N, polynomial case
constexpr int kMaxRationalDegree = 20;           // 3p - 1 <= kMaxN for rational pieces
static_assert(3 * kMaxRationalDegree <= kMaxN);

using Coeffs = std::array<double, kMaxN>;

// Pascal's triangle up to the highest degree a product can have, built once.
struct Binomials {
  std::array<std::array<double, kMaxN>, kMaxN> c{};
  Binomials() {
    for (int n = 0; n < kMaxN; ++n) {
      c[n][0] = 1.0;
      for (int k = 1; k <= n; ++k) c[n][k] = c[n - 1][k - 1] + (k < n ? c[n - 1][k] : 0.0);
    }
  }
};
const Binomials& binomials() {
  static const Binomials b;
  return b;
}

// Bernstein product: (sum a_i B^m1_i)(sum b_j B^m2_j) = sum c_k B^(m1+m2)_k with
// c_k = sum_{i+j=k} C(m1,i) C(m2,j) / C(m1+m2,k) a_i b_j; term(i, j) gives a_i b_j.
template <class Term>
void product(int m1, int m2, Term&& term, double* out) {
  const auto& B = binomials().c;
  for (int k = 0; k <= m1 + m2; ++k) {
    double s = 0.0;
    int i0 = std::max(0, k - m2), i1 = std::min(m1, k);
    for (int i = i0; i <= i1; ++i) s += B[m1][i] * B[m2][k - i] * term(i, k - i);
    out[k] = s / B[m1 + m2][k];
  }
}

// de Casteljau split of a coefficient array at 1/2.
void splitCoeffs(const double* c, int m, double* left, double* right) {
  double tmp[kMaxN];
  std::copy(c, c + m + 1, tmp);
  left[0] = tmp[0];
  right[m] = tmp[m];
  for (int r = 1; r <= m; ++r) {
    for (int i = 0; i <= m - r; ++i) tmp[i] = 0.5 * (tmp[i] + tmp[i + 1]);
    left[r] = tmp[0];
    right[m - r] = tmp[m - r];
  }
}

// sum c_k B^m_k(s) by Horner's rule in r = s / (1 - s) (or on the mirrored
// polynomial for s > 1/2, so the ratio stays <= 1): O(m) instead of de Casteljau's O(m^2).
double bernstein(const double* c, int m, double s) {
  const auto& B = binomials().c;
  bool mirror = s > 0.5;
  double t = mirror ? 1.0 - s : s, r = t / (1.0 - t), acc = 0.0;
  for (int k = m; k >= 0; --k) acc = acc * r + B[m][k] * c[mirror ? m - k : k];
  double scale = 1.0;
  for (int k = 0; k < m; ++k) scale *= 1.0 - t;
  return acc * scale;
}

// Value and derivative (in s) of a Bernstein polynomial at s in [0, 1].
double evalCoeffs(const double* c, int m, double s, double& d) {
  if (m == 0) {
    d = 0.0;
    return c[0];
  }
  double dc[kMaxN];
  for (int k = 0; k < m; ++k) dc[k] = m * (c[k + 1] - c[k]);
  d = bernstein(dc, m - 1, s);
  return bernstein(c, m, s);
}

struct Solver {
  const Vec4* cp;
  int p;
  const Vec3& q;
  int m;  // degree of N
  PieceHit best{0.0, Vec3::Zero(), kInf};

  void candidate(double t) {
    Vec3 pt = bezierPoint(cp, p, t);
    double d = (pt - q).norm();
    if (d < best.distance || (d == best.distance && t < best.t)) best = {t, pt, d};
  }

  double noise = 0.0;  // coefficients within +-noise of 0 count as either sign

  // c: coefficients of N on [a, b].
  void isolate(const double* c, double a, double b, int depth) {
    int changes = 0, firstSign = 0, lastSign = 0;
    bool neg = false, pos = false;
    for (int k = 0; k <= m; ++k) {
      int s = c[k] > noise ? 1 : (c[k] < -noise ? -1 : 0);
      if (s == 0) continue;
      if (firstSign == 0) firstSign = s;
      else if (s != lastSign) ++changes;
      lastSign = s;
      neg = neg || s < 0;
      pos = pos || s > 0;
    }
    if (!neg) return candidate(a);  // N >= 0: distance grows on [a, b]
    if (!pos) return candidate(b);  // N <= 0: distance shrinks
    if (changes == 1) {
      if (firstSign > 0) {  // a maximum inside: the ends are the candidates
        candidate(a);
        candidate(b);
        return;
      }
      double fa = c[0] < 0.0 ? c[0] : -std::numeric_limits<double>::min();
      double fb = c[m] > 0.0 ? c[m] : std::numeric_limits<double>::min();
      auto f = [&](double s, double& d) { return evalCoeffs(c, m, s, d); };
      double s = solveBracketed(f, 0.0, 1.0, fa, fb);
      return candidate(s >= 1.0 ? b : a + s * (b - a));
    }
    if (depth >= 48 || !(b - a > 1e-15)) {
      candidate(a);
      candidate(0.5 * (a + b));
      candidate(b);
      return;
    }
    double cl[kMaxN], cr[kMaxN];
    splitCoeffs(c, m, cl, cr);
    double mid = 0.5 * (a + b);
    isolate(cl, a, mid, depth + 1);
    isolate(cr, mid, b, depth + 1);
  }
};

}  // namespace

void bezierEval(const Vec4* cp, int p, double t, Vec3& pt, Vec3* d1, Vec3* d2) {
  Vec4 b[kMaxBezierDegree + 1];
  std::copy(cp, cp + p + 1, b);
  Vec4 h, h1 = Vec4::Zero(), h2 = Vec4::Zero();
  if (p == 1) {
    h = (1.0 - t) * b[0] + t * b[1];
    h1 = b[1] - b[0];
  } else {
    for (int r = 1; r <= p - 2; ++r)
      for (int i = 0; i <= p - r; ++i) b[i] = (1.0 - t) * b[i] + t * b[i + 1];
    // Three points left: second derivative from their differences.
    h2 = p * (p - 1.0) * (b[2] - 2.0 * b[1] + b[0]);
    Vec4 c0 = (1.0 - t) * b[0] + t * b[1], c1 = (1.0 - t) * b[1] + t * b[2];
    h1 = p * (c1 - c0);
    h = (1.0 - t) * c0 + t * c1;
  }
  double w = h.w();
  pt = h.head<3>() / w;
  if (d1 || d2) {
    Vec3 v1 = (h1.head<3>() - pt * h1.w()) / w;
    if (d1) *d1 = v1;
    if (d2) *d2 = (h2.head<3>() - 2.0 * v1 * h1.w() - pt * h2.w()) / w;
  }
}

Vec3 bezierPoint(const Vec4* cp, int p, double t) {
  Vec4 b[kMaxBezierDegree + 1];
  std::copy(cp, cp + p + 1, b);
  for (int r = 1; r <= p; ++r)
    for (int i = 0; i <= p - r; ++i) b[i] = (1.0 - t) * b[i] + t * b[i + 1];
  return b[0].head<3>() / b[0].w();
}

void bezierSplit(const Vec4* cp, int p, double t, Vec4* left, Vec4* right) {
  Vec4 b[kMaxBezierDegree + 1];
  std::copy(cp, cp + p + 1, b);
  left[0] = b[0];
  right[p] = b[p];
  for (int r = 1; r <= p; ++r) {
    for (int i = 0; i <= p - r; ++i) b[i] = (1.0 - t) * b[i] + t * b[i + 1];
    left[r] = b[0];
    right[p - r] = b[p - r];
  }
}

PieceHit bezierNearest(const Vec4* cp, int p, bool rational, const Vec3& q) {
  Vec3 d[kMaxBezierDegree + 1], dd[kMaxBezierDegree];
  double w[kMaxBezierDegree + 1], dw[kMaxBezierDegree];
  // Magnitudes before cancellation, including the rounding of D = P - q w itself.
  double qn = q.norm(), dMax = 0.0, wMax = 0.0, dwMax = 0.0;
  for (int i = 0; i <= p; ++i) {
    d[i] = cp[i].head<3>() - q * cp[i].w();
    w[i] = cp[i].w();
    dMax = std::max(dMax, cp[i].head<3>().norm() + qn * w[i]);
    wMax = std::max(wMax, w[i]);
  }
  for (int i = 0; i < p; ++i) {
    dd[i] = p * (d[i + 1] - d[i]);  // D' in Bernstein form of degree p - 1
    dw[i] = p * (w[i + 1] - w[i]);
    dwMax = std::max(dwMax, std::fabs(dw[i]));
  }
  double ddMax = 2.0 * p * dMax;
  Solver s{cp, p, q, 0};
  double c[kMaxN];
  auto dDot = [&](int i, int j) { return d[i].dot(dd[j]); };
  double scale;
  if (!rational || p > kMaxRationalDegree) {
    // N = D . D' (degree 2p - 1). Rational pieces above the degree limit cannot
    // come from the factories (NURBS degree <= 10), so this only serves w = 1.
    s.m = 2 * p - 1;
    product(p, p - 1, dDot, c);
    scale = dMax * ddMax;
  } else {
    s.m = 3 * p - 1;
    double a[kMaxN], g[kMaxN], n1[kMaxN], n2[kMaxN];
    product(p, p - 1, dDot, a);                                          // A = D . D'
    product(p, p, [&](int i, int j) { return d[i].dot(d[j]); }, g);      // E = |D|^2
    product(2 * p - 1, p, [&](int i, int j) { return a[i] * w[j]; }, n1);  // A w
    product(2 * p, p - 1, [&](int i, int j) { return g[i] * dw[j]; }, n2);  // E w'
    for (int k = 0; k <= s.m; ++k) c[k] = n1[k] - n2[k];
    scale = dMax * ddMax * wMax + dMax * dMax * dwMax;
  }
  // Rounding bound of the coefficients: a few ulps per term of each sum.
  s.noise = 8.0 * (s.m + 4) * std::numeric_limits<double>::epsilon() * scale;
  s.candidate(0.0);
  s.candidate(1.0);
  if (q.allFinite()) s.isolate(c, 0.0, 1.0, 0);
  return s.best;
}

}  // namespace cl::geo::detail
