// Arc length of a curve without a closed form, by Gauss-Legendre quadrature.
//
// At construction the domain is cut at the given breaks (piece ends, where the
// speed may not be smooth) and each interval is halved until a 16-point rule and
// the two 16-point rules on its halves agree to 2e-14 relative. The cumulative
// lengths at the cuts are stored, so lengthAt(u) is one 16-point rule over part of
// one converged interval, and paramAt(s) is a binary search followed by
// bracketed Newton steps (ds/du = speed).
//
// Work budget. The speed of a piece is computed from differences of its control
// points, so it carries rounding noise of about eps * |points| / |differences|
// relative (1e-13 for a G5.1 control point 0.02 mm off a point at 10 mm, 1e-10
// for a million control points 0.01 mm apart 10 m from the origin): below that
// level halving cannot make the rules agree, and once walked every branch to depth
// 30 (2^30 intervals: a hang and gigabytes). So halving also stops
//  - at the noise floor: when the disagreement no longer shrinks (it falls by many
//    orders per halving while the rule converges, by 4x at a kink of the speed);
//  - at depth 30, and after kRefineBudgetPerBreak stored intervals per break
//    interval on average (at least kRefineBudgetMin in all);
//  - at once when the speed is not finite (a degenerate piece).
// The fallback keeps the interval's two 16-point halves: the error is then at the
// noise level of the speed itself, which no quadrature can beat.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/numeric.h"

namespace cl::geo::detail {

class ArcLengthTable {
 public:
  ArcLengthTable() = default;

  // speed(u) = |C'(u)|; `breaks` sorted, first = u0, last = u1.
  static constexpr std::size_t kRefineBudgetPerBreak = 64;
  static constexpr std::size_t kRefineBudgetMin = 1 << 16;

  template <class Speed>
  void build(Speed&& speed, const std::vector<double>& breaks) {
    cut_.assign(1, breaks.front());
    cum_.assign(1, 0.0);
    budget_ = std::max(kRefineBudgetMin, kRefineBudgetPerBreak * breaks.size());
    cut_.reserve(2 * breaks.size());
    cum_.reserve(2 * breaks.size());
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
      if (breaks[i + 1] > breaks[i])
        refine(speed, breaks[i], breaks[i + 1], integrate(gauss16(), speed, breaks[i], breaks[i + 1]), 0, kInf);
    }
  }

  double total() const { return cum_.back(); }
  std::size_t memoryBytes() const { return (cut_.capacity() + cum_.capacity()) * sizeof(double); }

  template <class Speed>
  double lengthAt(Speed&& speed, double u) const {
    if (!(u > cut_.front())) return 0.0;
    if (u >= cut_.back()) return cum_.back();
    std::size_t j = interval(u);
    return cum_[j] + integrate(gauss16(), speed, cut_[j], u);
  }

  template <class Speed>
  double paramAt(Speed&& speed, double s) const {
    if (!(s > 0.0)) return cut_.front();
    if (s >= cum_.back()) return cut_.back();
    std::size_t j = static_cast<std::size_t>(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin()) - 1;
    if (j + 1 >= cum_.size()) j = cum_.size() - 2;
    double a = cut_[j], b = cut_[j + 1], target = s - cum_[j];
    // Newton on S(u) - target with S(u) = length from a, bracketed by [lo, hi].
    // The first guess is the linear interpolation (the interval is short and the
    // speed nearly constant on it); after it, S is updated by integrating over
    // each Newton step only, which an 8-point rule does to full precision.
    double lo = a, hi = b;
    double u = a + (b - a) * target / (cum_[j + 1] - cum_[j]);
    double S = integrate(gauss16(), speed, a, u);
    for (int it = 0; it < 100; ++it) {
      double f = S - target;
      if (f == 0.0) return u;
      if (f < 0.0) lo = u;
      else hi = u;
      double un = u - f / speed(u);
      // Converged when the step is below the resolution of u (test this before
      // the bracket: such a step may land exactly on the bracket end).
      if (std::fabs(un - u) <= 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(u) + 1e-300) return u;
      bool bisect = !(un > lo && un < hi);
      if (bisect) un = 0.5 * (lo + hi);
      S = bisect ? integrate(gauss16(), speed, a, un) : S + integrate(gauss8(), speed, u, un);
      u = un;
    }
    return u;
  }

 private:
  std::size_t interval(double u) const {
    std::size_t j = static_cast<std::size_t>(std::upper_bound(cut_.begin(), cut_.end(), u) - cut_.begin());
    return j == 0 ? 0 : std::min(j - 1, cut_.size() - 2);
  }

  template <class Speed>
  void refine(Speed& speed, double a, double b, double whole, int depth, double parentDiff) {
    double m = 0.5 * (a + b);
    if (!(m > a && m < b)) {
      cut_.push_back(b);
      cum_.push_back(cum_.back() + whole);
      return;
    }
    double left = integrate(gauss16(), speed, a, m);
    double right = integrate(gauss16(), speed, m, b);
    double halves = left + right;
    double diff = std::fabs(whole - halves);
    // 2e-14 relative is well above the rounding noise of a 16-term sum; the
    // stored halves are then far below 1e-12 relative. The nodes themselves carry
    // the rounding of u: on an interval short against |u| (a million-piece spline
    // on [0, 1]) the speed at a node is only known to ~eps |u| / (b - a) relative,
    // and no subdivision gets below that, so that is the floor (it was what kept a
    // 10^6-point B-spline refining every piece to its noise-floor depth).
    const double uNoise = 16.0 * std::numeric_limits<double>::epsilon() * std::max(std::fabs(a), std::fabs(b)) / (b - a);
    bool settled = diff <= std::max(2e-14, uNoise) * halves + 1e-300;
    bool noiseFloor = depth >= 2 && diff > 0.5 * parentDiff;
    if (settled || noiseFloor || depth >= 30 || !std::isfinite(halves) || cut_.size() >= budget_) {
      cut_.push_back(m);
      cum_.push_back(cum_.back() + left);
      cut_.push_back(b);
      cum_.push_back(cum_.back() + right);
      return;
    }
    refine(speed, a, m, left, depth + 1, diff);
    refine(speed, m, b, right, depth + 1, diff);
  }

  std::vector<double> cut_, cum_;
  std::size_t budget_ = kRefineBudgetMin;
};

}  // namespace cl::geo::detail
