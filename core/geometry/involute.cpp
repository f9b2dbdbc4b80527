// Involute of a circle of radius r about c, turned by gamma:
//   p(t) = c + r (e(theta) + t n(theta)),  theta = t + gamma,
//   e = (cos theta, sin theta),  n = (sin theta, -cos theta),
// so p'(t) = r t e(theta), |p'| = r t, s = r t^2 / 2 and curvature 1 / (r t).
//
// Parameter: u = sigma t with sigma = sign(to - from), so u increases along
// travel (u is the roll angle when unwinding outwards, from < to).
#include <algorithm>
#include <cmath>

#include "geometry/curves.h"
#include "geometry/numeric.h"

namespace cl::geo {

namespace {

using detail::Best;
using detail::kTwoPi;

class Involute final : public Curve {
 public:
  Involute(const Vec3& c, double r, double from, double to, double gamma)
      : c_(c), r_(r), gamma_(gamma), tFrom_(from), sigma_(to > from ? 1.0 : -1.0), u0_(sigma_ * from),
        u1_(sigma_ * to), tLo_(std::min(from, to)), tHi_(std::max(from, to)) {}

  std::string_view kind() const override { return "involute"; }
  std::unique_ptr<Curve> clone() const override { return std::make_unique<Involute>(*this); }
  int dim() const override { return c_.z() == 0.0 ? 2 : 3; }
  double u0() const override { return u0_; }
  double u1() const override { return u1_; }

  Vec3 point(double u) const override { return at(sigma_ * std::clamp(u, u0_, u1_)); }
  void eval(double u, Vec3& p, Vec3& d1, Vec3& d2) const override {
    double t = sigma_ * std::clamp(u, u0_, u1_), th = t + gamma_;
    Vec3 e(std::cos(th), std::sin(th), 0.0), n(e.y(), -e.x(), 0.0);
    p = c_ + r_ * (e + t * n);
    d1 = (sigma_ * r_ * t) * e;
    d2 = r_ * (e - t * n);
  }

  double length() const override { return 0.5 * r_ * (tHi_ * tHi_ - tLo_ * tLo_); }
  double lengthAt(double u) const override {
    double t = sigma_ * std::clamp(u, u0_, u1_);
    return sigma_ * 0.5 * r_ * (t * t - tFrom_ * tFrom_);
  }
  double paramAt(double s) const override {
    s = std::clamp(s, 0.0, length());
    double t2 = tFrom_ * tFrom_ + sigma_ * 2.0 * s / r_;
    return std::clamp(sigma_ * std::sqrt(std::max(0.0, t2)), u0_, u1_);
  }

  // g(t) = |p(t) - q|^2 / 2 has g'(t) = r t (r - rho cos(theta - alpha)) with
  // (rho, alpha) the polar coordinates of q about c. Inside the base circle
  // (rho <= r) g only grows with t. Outside, the minima are at
  // theta = alpha + beta + 2 pi m, beta = acos(r / rho): there q lies on the normal,
  // which is the tangent to the base circle, at signed length L = sqrt(rho^2 - r^2)
  // from its foot, so the distance is |L - r t_m|. That is smallest for t_m
  // nearest L / r, so the closed form needs only that m, its neighbours and the ends.
  Nearest nearest(const Vec3& q) const override { return search(q, u0_); }
  Nearest nearestFrom(const Vec3& q, double uHint) const override { return search(q, uHint); }

  bool bounds(Vec3& lo, Vec3& hi) const override {
    double rmax = r_ * std::sqrt(1.0 + tHi_ * tHi_);  // |p - c| = r sqrt(1 + t^2)
    lo = c_ - Vec3(rmax, rmax, 0.0);
    hi = c_ + Vec3(rmax, rmax, 0.0);
    return true;
  }

 private:
  Vec3 at(double t) const {
    double th = t + gamma_;
    Vec3 e(std::cos(th), std::sin(th), 0.0), n(e.y(), -e.x(), 0.0);
    return c_ + r_ * (e + t * n);
  }

  Nearest search(const Vec3& q, double pref) const {
    if (!q.allFinite()) return Nearest{u0_, point(u0_), std::numeric_limits<double>::quiet_NaN()};
    Best best(pref);
    best.offer(u0_, point(u0_), q);
    best.offer(u1_, point(u1_), q);
    double x = q.x() - c_.x(), y = q.y() - c_.y(), rho = std::hypot(x, y);
    if (rho > r_) {
      double tStar = std::atan2(y, x) + std::acos(r_ / rho) - gamma_;
      double len = std::sqrt((rho - r_) * (rho + r_));
      double mLo = std::ceil((tLo_ - tStar) / kTwoPi), mHi = std::floor((tHi_ - tStar) / kTwoPi);
      if (mLo <= mHi) {
        double m = std::clamp(std::round((len / r_ - tStar) / kTwoPi), mLo, mHi);
        for (double k = std::max(mLo, m - 1.0); k <= std::min(mHi, m + 1.0); k += 1.0) {
          double t = std::clamp(tStar + kTwoPi * k, tLo_, tHi_);
          best.offer(sigma_ * t, at(t), q);
        }
      }
    }
    return best.n;
  }

  Vec3 c_;
  double r_, gamma_, tFrom_, sigma_, u0_, u1_, tLo_, tHi_;
};

}  // namespace

std::unique_ptr<Curve> makeInvolute(const Vec3& center, double baseRadius, double fromRad, double toRad,
                                    double rotationRad) {
  if (!center.allFinite()) throw GeometryError("center must be finite", "center");
  if (!(std::isfinite(baseRadius) && baseRadius > 0.0))
    throw GeometryError("base_radius must be > 0 (got " + detail::num(baseRadius) + ")", "base_radius");
  if (!(std::isfinite(fromRad) && fromRad >= 0.0))
    throw GeometryError("from angle must be >= 0 (got " + detail::num(fromRad) + " rad)", "from");
  if (!(std::isfinite(toRad) && toRad >= 0.0))
    throw GeometryError("to angle must be >= 0 (got " + detail::num(toRad) + " rad)", "to");
  if (fromRad == toRad) throw GeometryError("to angle equals from angle: the involute needs a range", "to");
  if (!std::isfinite(rotationRad)) throw GeometryError("rotation must be finite", "rotation");
  return std::make_unique<Involute>(center, baseRadius, fromRad, toRad, rotationRad);
}

std::unique_ptr<Curve> makeInvolute(const Vec3& center, double baseRadius, double fromRad, double toRad) {
  return makeInvolute(center, baseRadius, fromRad, toRad, 0.0);
}

}  // namespace cl::geo
