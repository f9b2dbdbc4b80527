// The arc LinuxCNC cuts when an I/J/K end point is not exactly on the circle:
// about the programmed centre, the radius changes linearly with the angle
// travelled (an Archimedean spiral, emcpose's PmCircle "spiral" term), with an
// optional linear rise along the plane normal (a conical helix).
//
// Parameter: u = angle travelled from the start, u in [0, L], L = |sweep|:
//   r(u)   = R0 + k u,               k = (R1 - R0) / L
//   phi(u) = start + sign(sweep) u
//   p(u)   = c + r(u) (cos phi e1 + sin phi e2) + kappa u n,   kappa = rise / L
// so p'(u) = k radial + sigma r(u) tangential + kappa n and |p'|^2 = r^2 + a^2
// with a^2 = k^2 + kappa^2: the arc length has a closed form (below).
#include <algorithm>
#include <cmath>

#include "geometry/curves.h"
#include "geometry/numeric.h"

namespace cl::geo {

namespace {

using detail::Best;
using detail::kPi;
using detail::kTwoPi;

class Spiral final : public Curve {
 public:
  explicit Spiral(const ArcSpec& s)
      : c_(s.center), e1_(s.e1), e2_(s.e2), n_(s.e1.cross(s.e2)), r0_(s.radius), start_(s.start),
        sigma_(s.sweep > 0 ? 1.0 : -1.0), len_(std::fabs(s.sweep)), k_((s.endRadius - s.radius) / len_),
        kappa_(s.rise / len_), a_(std::hypot(k_, kappa_)), rmax_(std::max(s.radius, s.endRadius)) {
    total_ = lengthTo(len_);
    // Pieces of at most an eighth of a turn for the nearest-point search.
    pieces_ = static_cast<int>(std::min(1e6, std::ceil(len_ / (kPi / 4.0))));
  }

  std::string_view kind() const override { return "spiral"; }
  std::unique_ptr<Curve> clone() const override { return std::make_unique<Spiral>(*this); }
  int dim() const override { return c_.z() == 0.0 && e1_.z() == 0.0 && e2_.z() == 0.0 && kappa_ == 0.0 ? 2 : 3; }
  double u0() const override { return 0.0; }
  double u1() const override { return len_; }

  Vec3 point(double u) const override {
    u = std::clamp(u, 0.0, len_);
    double phi = start_ + sigma_ * u;
    return c_ + (r0_ + k_ * u) * (std::cos(phi) * e1_ + std::sin(phi) * e2_) + (kappa_ * u) * n_;
  }
  void eval(double u, Vec3& p, Vec3& d1, Vec3& d2) const override {
    u = std::clamp(u, 0.0, len_);
    double phi = start_ + sigma_ * u, cs = std::cos(phi), sn = std::sin(phi), r = r0_ + k_ * u;
    Vec3 radial = cs * e1_ + sn * e2_, tang = sigma_ * (-sn * e1_ + cs * e2_);
    p = c_ + r * radial + (kappa_ * u) * n_;
    d1 = k_ * radial + r * tang + kappa_ * n_;
    d2 = 2.0 * k_ * tang - r * radial;
  }

  double length() const override { return total_; }
  double lengthAt(double u) const override { return lengthTo(std::clamp(u, 0.0, len_)); }
  double paramAt(double s) const override {
    if (!(s > 0.0)) return 0.0;
    if (s >= total_) return len_;
    // The length is convex in u (its derivative sqrt(r^2 + a^2) is monotonic in u),
    // so bracketed Newton from the proportional guess converges in a few steps.
    auto f = [&](double u, double& d) {
      double r = r0_ + k_ * u;
      d = std::sqrt(r * r + a_ * a_);
      return lengthTo(u) - s;
    };
    return detail::solveBracketed(f, 0.0, len_, -s, total_ - s, len_ * s / total_);
  }

  Nearest nearest(const Vec3& q) const override { return search(q, 0.0, false); }
  Nearest nearestFrom(const Vec3& q, double uHint) const override { return search(q, uHint, true); }

  // The spiral lies in the annulus rmin..rmax of its plane, between the heights
  // of its ends: the box of the full circle of rmax (a proven, not tight, bound).
  bool bounds(Vec3& lo, Vec3& hi) const override {
    for (int k = 0; k < 3; ++k) {
      double amp = rmax_ * std::hypot(e1_[k], e2_[k]);
      double rz = kappa_ * len_ * n_[k];
      lo[k] = c_[k] - amp + std::min(0.0, rz);
      hi[k] = c_[k] + amp + std::max(0.0, rz);
    }
    return true;
  }

  std::vector<Vec3> polyline(double tol) const override {
    double step = tol > 0.0 && tol < rmax_ ? 2.0 * std::acos(1.0 - tol / rmax_) : kPi / 2.0;
    step = std::min(step, kPi / 2.0);
    double n = std::clamp(std::ceil(len_ / step), 1.0, 1e7);
    std::vector<Vec3> out;
    out.reserve(static_cast<std::size_t>(n) + 1);
    for (double i = 0; i <= n; ++i) out.push_back(point(i == n ? len_ : len_ * (i / n)));
    return out;
  }

 private:
  // Length from 0 to u: integral of S(r) = sqrt(r^2 + a^2) dr / k from R0 to r.
  // With F(r) = (r S + a^2 asinh(r / a)) / 2 the closed form (F(r) - F(R0)) / k is
  // rewritten so that every difference is a multiple of r - R0 = k u, which
  // cancels the division by k (no loss of digits for nearly circular spirals):
  //   r S(r) - R0 S(R0) = k u (S(r) + R0 (r + R0) / (S(r) + S(R0)))
  //   asinh(x) - asinh(y) = asinh((x^2 - y^2) / (x sqrt(1 + y^2) + y sqrt(1 + x^2)))
  double lengthTo(double u) const {
    if (u <= 0.0) return 0.0;
    double r = r0_ + k_ * u, s1 = std::sqrt(r * r + a_ * a_), s0 = std::sqrt(r0_ * r0_ + a_ * a_);
    double first = u * (s1 + r0_ * (r + r0_) / (s1 + s0));
    double x = r / a_, y = r0_ / a_;
    double D = x * std::sqrt(1.0 + y * y) + y * std::sqrt(1.0 + x * x);
    // a^2 / k * asinh(z) with z = k u (r + R0) / (a^2 D) = u (r + R0) / D * asinh(z) / z.
    double z = (k_ * u) * (r + r0_) / (a_ * a_ * D);
    double ratio = std::fabs(z) < 1e-4 ? 1.0 - z * z / 6.0 + 3.0 * z * z * z * z / 40.0 : std::asinh(z) / z;
    double second = u * (r + r0_) / D * ratio;
    return 0.5 * (first + second);
  }

  // h(u) = (p(u) - q) . p'(u) = d/du |p - q|^2 / 2. With q's plane coordinates
  // (rho, alpha) and height z, and psi = phi - alpha:
  //   h(u)  = r k - k rho cos psi + sigma r rho sin psi + kappa^2 u - kappa z
  //   h'(u) = k^2 + kappa^2 + 2 sigma k rho sin psi + r rho cos psi
  // |h'| <= M = a^2 + (2 |k| + rmax) rho on the whole spiral. On a piece [u0, u1]
  // h cannot vanish when |h(u0)| + |h(u1)| > M (u1 - u0) with equal signs, so
  // pieces are halved only where a root may hide; a minimum of the distance is a
  // root where h rises through zero (bracketed Newton). Pieces whose lower bound
  // |p(m) - q| - vmax (u1 - u0) / 2 reaches the best distance are skipped, so the
  // answer is the global minimum over the spiral (candidates: the roots and ends).
  Nearest search(const Vec3& q, double pref, bool tracked) const {
    if (!q.allFinite()) return Nearest{0.0, point(0.0), std::numeric_limits<double>::quiet_NaN()};
    Best best(pref);
    Vec3 d = q - c_;
    double x = d.dot(e1_), y = d.dot(e2_), z = d.dot(n_);
    double rho = std::hypot(x, y), alpha = std::atan2(y, x);
    double M = a_ * a_ + (2.0 * std::fabs(k_) + rmax_) * rho;
    double vmax = std::sqrt(rmax_ * rmax_ + a_ * a_);
    auto h = [&](double u, double& dh) {
      double r = r0_ + k_ * u, psi = start_ + sigma_ * u - alpha, cs = std::cos(psi), sn = std::sin(psi);
      dh = a_ * a_ + 2.0 * sigma_ * k_ * rho * sn + r * rho * cs;
      return r * k_ - k_ * rho * cs + sigma_ * r * rho * sn + kappa_ * kappa_ * u - kappa_ * z;
    };
    auto hv = [&](double u) {
      double dd;
      return h(u, dd);
    };
    auto offer = [&](double u) { best.offer(u, point(u), q); };
    offer(0.0);
    offer(len_);
    double w = len_ / pieces_;
    struct Job {
      double a, b, ha, hb;
    };
    std::vector<Job> stack;
    auto piece = [&](int i) {
      double a = i * w, b = i + 1 == pieces_ ? len_ : (i + 1) * w;
      stack.push_back({a, b, hv(a), hv(b)});
      while (!stack.empty()) {
        Job j = stack.back();
        stack.pop_back();
        double m = 0.5 * (j.a + j.b), half = 0.5 * (j.b - j.a);
        if ((point(m) - q).norm() - vmax * half >= best.n.distance) continue;
        if (j.ha <= 0.0 && j.hb >= 0.0) {
          if (j.ha < 0.0 || j.hb > 0.0) offer(detail::solveBracketed(h, j.a, j.b, j.ha, j.hb));
          else offer(j.a);
          // One sign change found; another pair of roots may still hide inside
          // only when h' changes sign, which the split below also catches.
        }
        bool sameSign = (j.ha > 0.0 && j.hb > 0.0) || (j.ha < 0.0 && j.hb < 0.0);
        if (sameSign && std::fabs(j.ha) + std::fabs(j.hb) > M * (j.b - j.a)) continue;
        if (!sameSign && M * (j.b - j.a) <= std::fabs(j.hb - j.ha) * (1.0 + 1e-12)) continue;  // h monotonic enough: one root
        if (j.b - j.a <= 1e-12 * std::max(1.0, len_)) {
          offer(m);
          continue;
        }
        double hm = hv(m);
        stack.push_back({m, j.b, hm, j.hb});
        stack.push_back({j.a, m, j.ha, hm});
      }
    };
    int first = 0;
    if (tracked) {
      first = std::clamp(static_cast<int>(std::clamp(pref, 0.0, len_) / w), 0, pieces_ - 1);
      piece(first);
    }
    for (int i = 0; i < pieces_; ++i)
      if (!tracked || i != first) piece(i);
    return best.n;
  }

  Vec3 c_, e1_, e2_, n_;
  double r0_, start_, sigma_, len_, k_, kappa_, a_, rmax_;
  double total_ = 0.0;
  int pieces_ = 1;
};

}  // namespace

namespace detail {
std::unique_ptr<Curve> makeSpiral(const ArcSpec& s) { return std::make_unique<Spiral>(s); }
}  // namespace detail

}  // namespace cl::geo
