#include "motion/feed_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cl::motion {

Transition makeTransition(double v0, double v1, const ProfileLimits& lim) {
  Transition t;
  t.v0 = v0;
  t.v1 = v1;
  double dv = std::fabs(v1 - v0);
  if (dv == 0.0 || lim.profile == Profile::Constant) return t;  // a jump (constant) or nothing
  t.sign = v1 > v0 ? 1.0 : -1.0;
  const double A = lim.accel;
  if (lim.profile == Profile::Trapezoid) {
    t.apeak = A;
    t.ta = dv / A;
    return t;
  }
  const double J = lim.jerk;
  t.jerk = J;
  if (dv >= A * A / J) {  // reaches the acceleration limit
    t.tj = A / J;
    t.ta = dv / A - A / J;
    t.apeak = A;
  } else {  // triangular acceleration
    t.tj = std::sqrt(dv / J);
    t.ta = 0.0;
    t.apeak = J * t.tj;
  }
  return t;
}

void Transition::at(double tau, double& s, double& v, double& a) const {
  tau = std::clamp(tau, 0.0, duration());
  if (sign == 0.0) {
    s = v0 * tau;
    v = v0;
    a = 0;
    return;
  }
  const double sg = sign;
  if (tj == 0.0) {  // trapezoid: constant acceleration
    s = v0 * tau + 0.5 * sg * apeak * tau * tau;
    v = v0 + sg * apeak * tau;
    a = sg * apeak;
    return;
  }
  // S-curve: jerk up, constant acceleration, jerk down.
  const double J = jerk;
  double t1 = std::min(tau, tj);
  double s1 = v0 * t1 + sg * J * t1 * t1 * t1 / 6.0;
  double v1e = v0 + sg * J * t1 * t1 / 2.0;
  if (tau <= tj) {
    s = s1;
    v = v1e;
    a = sg * J * tau;
    return;
  }
  double t2 = std::min(tau - tj, ta);
  double s2 = s1 + v1e * t2 + 0.5 * sg * apeak * t2 * t2;
  double v2e = v1e + sg * apeak * t2;
  if (tau <= tj + ta) {
    s = s2;
    v = v2e;
    a = sg * apeak;
    return;
  }
  double t3 = tau - tj - ta;
  s = s2 + v2e * t3 + sg * (apeak * t3 * t3 / 2.0 - J * t3 * t3 * t3 / 6.0);
  v = v2e + sg * (apeak * t3 - J * t3 * t3 / 2.0);
  a = sg * (apeak - J * t3);
}

namespace {

// Highest speed reachable from v0 within `length` under the limits (<= cap).
double reachable(double v0, double length, double cap, const ProfileLimits& lim) {
  if (lim.profile == Profile::Constant) return cap;
  if (makeTransition(v0, cap, lim).length() <= length) return cap;
  double lo = v0, hi = cap;
  for (int it = 0; it < 100 && hi - lo > 1e-12 * std::max(1.0, hi); ++it) {
    double mid = 0.5 * (lo + hi);
    (makeTransition(v0, mid, lim).length() <= length ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

void SpeedProfile::addPiece(double length, double v0, double v1, double vmax, const ProfileLimits& lim) {
  auto push = [&](double dur, bool cruise, double v, const Transition& tr, double len) {
    if (dur <= 0.0) return;
    Phase ph{totalTime_, totalLength_, dur, cruise, v, tr};
    phases_.push_back(ph);
    totalTime_ += dur;
    totalLength_ += len;
  };
  if (lim.profile == Profile::Constant) {
    push(length / vmax, true, vmax, Transition{}, length);
    return;
  }
  // Peak speed vp in [max(v0, v1), vmax] with accel + decel fitting in `length`.
  auto need = [&](double vp) {
    return makeTransition(v0, vp, lim).length() + makeTransition(vp, v1, lim).length();
  };
  double lo = std::max(v0, v1), hi = vmax, vp = vmax;
  if (need(vmax) > length) {
    for (int it = 0; it < 100 && hi - lo > 1e-12 * std::max(1.0, hi); ++it) {
      double mid = 0.5 * (lo + hi);
      (need(mid) <= length ? lo : hi) = mid;
    }
    vp = lo;
  }
  Transition up = makeTransition(v0, vp, lim), down = makeTransition(vp, v1, lim);
  double cruiseLen = std::max(0.0, length - up.length() - down.length());
  push(up.duration(), false, 0, up, up.length());
  if (cruiseLen > 0 && vp > 0) push(cruiseLen / vp, true, vp, Transition{}, cruiseLen);
  push(down.duration(), false, 0, down, down.length());
  // Round-off: make the piece end exactly at its length.
  totalLength_ += length - (up.length() + down.length() + cruiseLen);
}

SpeedProfile::SpeedProfile(const std::vector<FeedPiece>& pieces, const ProfileLimits& lim) {
  const std::size_t n = pieces.size();
  if (n == 0) throw std::invalid_argument("speed profile of an empty path");
  for (const auto& p : pieces)
    if (!(p.length >= 0) || !(p.vmax > 0)) throw std::invalid_argument("speed profile: bad piece");
  // Junction speeds: j[i] at the start of piece i, j[n] at the end.
  std::vector<double> j(n + 1, 0.0);
  const bool rest = lim.profile != Profile::Constant;
  for (std::size_t i = 0; i <= n; ++i) {
    double cap = std::numeric_limits<double>::infinity();
    if (i > 0) cap = std::min(cap, pieces[i - 1].vmax);
    if (i < n) cap = std::min(cap, pieces[i].vmax);
    if (rest && (i == 0 || i == n)) cap = 0.0;
    if (rest && i < n && pieces[i].stopAtStart) cap = 0.0;
    j[i] = cap;
  }
  if (rest) {
    for (std::size_t i = 0; i < n; ++i)  // forward: what acceleration allows
      j[i + 1] = std::min(j[i + 1], reachable(j[i], pieces[i].length, j[i + 1], lim));
    for (std::size_t i = n; i-- > 0;)  // backward: what braking allows
      j[i] = std::min(j[i], reachable(j[i + 1], pieces[i].length, j[i], lim));
  }
  for (std::size_t i = 0; i < n; ++i)
    if (pieces[i].length > 0) addPiece(pieces[i].length, j[i], j[i + 1], pieces[i].vmax, lim);
}

void SpeedProfile::at(double t, double& s, double& v, double& a) const {
  if (phases_.empty() || t <= 0) {
    s = 0;
    v = phases_.empty() ? 0 : (phases_[0].cruise ? phases_[0].v : phases_[0].tr.v0);
    a = 0;
    return;
  }
  if (t >= totalTime_) {
    s = totalLength_;
    v = 0;
    a = 0;
    return;
  }
  if (cursor_ >= phases_.size() || phases_[cursor_].t0 > t) cursor_ = 0;
  while (cursor_ + 1 < phases_.size() && phases_[cursor_ + 1].t0 <= t) ++cursor_;
  const Phase& ph = phases_[cursor_];
  double tau = t - ph.t0;
  if (ph.cruise) {
    s = ph.s0 + ph.v * tau;
    v = ph.v;
    a = 0;
  } else {
    double ds;
    ph.tr.at(tau, ds, v, a);
    s = ph.s0 + ds;
  }
  s = std::min(s, totalLength_);
}

}  // namespace cl::motion
