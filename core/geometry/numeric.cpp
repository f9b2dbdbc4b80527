#include "geometry/numeric.h"

#include <array>
#include <cstdio>

namespace cl::geo::detail {

namespace {

// Nodes are the roots of P_n, found by Newton from the Chebyshev-like guess
// cos(pi (i + 3/4) / (n + 1/2)); weights 2 / ((1 - x^2) P_n'(x)^2).
template <std::size_t N>
struct Rule {
  std::array<double, N> x{}, w{};
  Rule() {
    for (std::size_t i = 0; i < N; ++i) {
      double z = std::cos(kPi * (static_cast<double>(i) + 0.75) / (static_cast<double>(N) + 0.5));
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;  // P_0, P_1
        for (std::size_t k = 2; k <= N; ++k) {
          double kk = static_cast<double>(k);
          double p2 = ((2.0 * kk - 1.0) * z * p1 - (kk - 1.0) * p0) / kk;
          p0 = p1;
          p1 = p2;
        }
        dp = static_cast<double>(N) * (z * p1 - p0) / (z * z - 1.0);
        double dz = p1 / dp;
        z -= dz;
        if (std::fabs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};

}  // namespace

const GaussRule& gauss16() {
  static const Rule<16> rule;
  static const GaussRule g{rule.x, rule.w};
  return g;
}

const GaussRule& gauss8() {
  static const Rule<8> rule;
  static const GaussRule g{rule.x, rule.w};
  return g;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void boxOf(std::span<const Vec3> pts, Vec3& lo, Vec3& hi) {
  lo = Vec3::Constant(kInf);
  hi = Vec3::Constant(-kInf);
  for (const Vec3& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

}  // namespace cl::geo::detail
