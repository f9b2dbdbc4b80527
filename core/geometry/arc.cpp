// Circular arcs, full circles (several turns allowed) and helices.
//
// Parameter: u = angle travelled from the start, in radians, u in [0, |sweep|]:
//   phi(u) = start + sign(sweep) u
//   p(u)   = c + R (cos phi e1 + sin phi e2) + kappa u n,   n = e1 x e2, kappa = rise / |sweep|
// so |p'| = sqrt(R^2 + kappa^2) is constant and the arc length is exact.
#include <algorithm>
#include <cmath>
#include <utility>

#include "geometry/curves.h"
#include "geometry/numeric.h"

namespace cl::geo {

namespace {

using detail::Best;
using detail::kPi;
using detail::kTwoPi;

class Arc final : public Curve {
 public:
  explicit Arc(const ArcSpec& s)
      : c_(s.center), e1_(s.e1), e2_(s.e2), r_(s.radius), start_(s.start), sigma_(s.sweep > 0 ? 1.0 : -1.0),
        len_(std::fabs(s.sweep)), kappa_(s.rise / std::fabs(s.sweep)),
        speed_(std::hypot(s.radius, s.rise / std::fabs(s.sweep))), p0_(at(0.0)), p1_(at(len_)) {}

  std::string_view kind() const override { return kappa_ != 0.0 ? "helix" : "arc"; }
  std::unique_ptr<Curve> clone() const override { return std::make_unique<Arc>(*this); }
  int dim() const override {
    return c_.z() == 0.0 && e1_.z() == 0.0 && e2_.z() == 0.0 && kappa_ == 0.0 ? 2 : 3;
  }
  double u0() const override { return 0.0; }
  double u1() const override { return len_; }

  // The ends are cached: composites of G-code arcs ask for them a lot.
  Vec3 point(double u) const override {
    if (!(u > 0.0)) return p0_;
    if (u >= len_) return p1_;
    return at(u);
  }
  void eval(double u, Vec3& p, Vec3& d1, Vec3& d2) const override {
    u = std::clamp(u, 0.0, len_);
    double phi = start_ + sigma_ * u, cs = std::cos(phi), sn = std::sin(phi);
    Vec3 radial = cs * e1_ + sn * e2_;
    p = c_ + r_ * radial + (kappa_ * u) * normal();
    d1 = (r_ * sigma_) * (-sn * e1_ + cs * e2_) + kappa_ * normal();
    d2 = -r_ * radial;
  }

  double length() const override { return len_ * speed_; }
  double lengthAt(double u) const override { return std::clamp(u, 0.0, len_) * speed_; }
  double paramAt(double s) const override { return std::clamp(s / speed_, 0.0, len_); }

  Nearest nearest(const Vec3& q) const override { return search(q, 0.0); }
  Nearest nearestFrom(const Vec3& q, double uHint) const override { return search(q, uHint); }

  bool bounds(Vec3& lo, Vec3& hi) const override;
  std::vector<Vec3> polyline(double tol) const override;

 private:
  Vec3 normal() const { return e1_.cross(e2_); }
  Vec3 at(double u) const {
    double phi = start_ + sigma_ * u;
    return c_ + r_ * (std::cos(phi) * e1_ + std::sin(phi) * e2_) + (kappa_ * u) * normal();
  }

  Nearest search(const Vec3& q, double pref) const {
    if (!q.allFinite()) return Nearest{0.0, p0_, std::numeric_limits<double>::quiet_NaN()};
    Best best(pref);
    if (len_ < kTwoPi || kappa_ != 0.0) {  // a full circle's ends are not special
      best.offer(0.0, p0_, q);
      best.offer(len_, p1_, q);
    }
    if (kappa_ == 0.0) circle(q, best);
    else helix(q, best);
    return best.n;
  }

  // Closed form: the nearest point of a circle is the radial projection of q into
  // the plane (seed 002 eq 3 with Q' tangent to the circle), or an end of the arc.
  void circle(const Vec3& q, Best& best) const {
    Vec3 d = q - c_;
    double x = d.dot(e1_), y = d.dot(e2_);
    if (x == 0.0 && y == 0.0) {
      // q on the axis: every point is equally near; keep to the preferred one.
      double u = std::clamp(best.pref, 0.0, len_);
      best.offer(u, point(u), q);
      return;
    }
    double uc = std::fmod(sigma_ * (std::atan2(y, x) - start_), kTwoPi);
    if (uc < 0.0) uc += kTwoPi;
    if (uc > len_) return;  // outside the swept angle: an end is nearest
    double rho = std::hypot(x, y), z = d.dot(normal());
    Vec3 p = c_ + (r_ / rho) * (x * e1_ + y * e2_);
    double dist = std::hypot(rho - r_, z);
    // On a circle run several times the same point recurs every 2 pi; report the
    // occurrence closest to the preferred parameter (the distance is the same).
    double mMax = std::floor((len_ - uc) / kTwoPi);
    double m = std::clamp(std::round((best.pref - uc) / kTwoPi), 0.0, mMax);
    best.offer(uc + kTwoPi * m, p, dist);
  }

  void helix(const Vec3& q, Best& best) const;

  Vec3 c_, e1_, e2_;
  double r_, start_, sigma_, len_, kappa_, speed_;
  Vec3 p0_, p1_;  // start and end
};

// Helix: with psi = sign(sweep) (phi - alpha), g(u) = |p(u) - q|^2 / 2 has
//   g'(u) = h(u) = A sin(psi0 + u) + kappa^2 u - kappa z,   A = R rho,
//   h'(u) = A cos(psi0 + u) + kappa^2,
// where (rho, alpha, z) are q's cylinder coordinates. h rises exactly where
// cos psi > -kappa^2 / A, i.e. on the turns psi in [2 pi j - beta, 2 pi j + beta]
// with beta = acos(-kappa^2 / A): each turn holds at most one root of h rising
// through zero, which is the one minimum of g on that turn (roots between the
// turns are maxima). When kappa^2 >= A, h rises everywhere and g has one minimum.
// A turn's minimum is found by bracketed Newton, started at psi = 2 pi j, the
// angle of q. Turns are visited outwards from the height of q, and the visit
// stops when a turn's lower bound sqrt((R - rho)^2 + dz^2) (dz = height gap)
// reaches the best distance, so the answer is global and a point near the helix
// costs one Newton solve however many turns the helix has.
void Arc::helix(const Vec3& q, Best& best) const {
  Vec3 d = q - c_, n = normal();
  double x = d.dot(e1_), y = d.dot(e2_), z = d.dot(n);
  double rho = std::hypot(x, y);
  double a = r_ * rho, k2 = kappa_ * kappa_;
  auto offer = [&](double u) { best.offer(u, point(u), q); };
  if (a == 0.0) {  // on the axis: g depends on the height only
    offer(std::clamp(z / kappa_, 0.0, len_));
    return;
  }
  double psi0 = sigma_ * (start_ - std::atan2(y, x));
  auto h = [&](double u, double& dh) {
    double ps = psi0 + u;
    dh = a * std::cos(ps) + k2;
    return a * std::sin(ps) + k2 * u - kappa_ * z;
  };
  auto rising = [&](double ua, double ub) {  // h increases on [ua, ub]
    double da, db;
    double fa = h(ua, da), fb = h(ub, db);
    if (fa <= 0.0 && fb >= 0.0 && (fa < 0.0 || fb > 0.0)) offer(detail::solveBracketed(h, ua, ub, fa, fb));
  };
  double ratio = k2 / a;
  if (ratio >= 1.0) {
    rising(0.0, len_);
    return;
  }
  double beta = std::acos(-ratio);
  auto range = [&](double j, double& ua, double& ub) {
    ua = std::max(0.0, kTwoPi * j - beta - psi0);
    ub = std::min(len_, kTwoPi * j + beta - psi0);
  };
  double radial2 = (r_ - rho) * (r_ - rho);
  auto lowerBound = [&](double j) {
    double ua, ub;
    range(j, ua, ub);
    double za = kappa_ * ua, zb = kappa_ * ub;
    double zlo = std::min(za, zb), zhi = std::max(za, zb);
    double dz = z < zlo ? zlo - z : (z > zhi ? z - zhi : 0.0);
    return std::sqrt(radial2 + dz * dz);
  };
  auto process = [&](double j) {
    double ua, ub;
    range(j, ua, ub);
    if (ub > ua) rising(ua, ub);
  };
  double jLo = std::ceil((psi0 - beta) / kTwoPi), jHi = std::floor((len_ + psi0 + beta) / kTwoPi);
  if (jLo > jHi) return;  // the whole arc lies where h falls: only its ends can be nearest
  double ustar = std::clamp(z / kappa_, 0.0, len_);
  double j0 = std::clamp(std::round((psi0 + ustar) / kTwoPi), jLo, jHi);
  process(j0);
  double left = j0 - 1.0, right = j0 + 1.0;
  for (;;) {
    double lbL = left >= jLo ? lowerBound(left) : detail::kInf;
    double lbR = right <= jHi ? lowerBound(right) : detail::kInf;
    if (!(std::min(lbL, lbR) < best.n.distance)) break;
    if (lbL <= lbR) process(left--);
    else process(right++);
  }
}

// Per axis k the circle part is R (v_k . (cos phi, sin phi)) with v_k = (e1_k, e2_k);
// its maximum R |v_k| is reached when the direction of v_k lies inside the swept
// angles (decided with cross products against the end directions), otherwise at
// an end; likewise the minimum with -v_k. The rise adds a linear part bounded by
// its two ends. Undecidable cases (cross products within rounding of 0) count as
// inside, which only makes the box larger.
bool Arc::bounds(Vec3& lo, Vec3& hi) const {
  struct V2 {
    double x, y;
  };
  auto dir = [&](const Vec3& p) {  // in-plane direction of an end point
    Vec3 d = p - c_;
    return V2{d.dot(e1_) / r_, d.dot(e2_) / r_};
  };
  // Counter-clockwise from s to e (swap the ends of a clockwise arc).
  V2 s = dir(p0_), e = dir(p1_);
  if (sigma_ < 0) std::swap(s, e);
  auto cross = [](V2 a, V2 b) { return a.x * b.y - a.y * b.x; };
  const double eps = 1e-12;
  auto inside = [&](V2 w) {
    if (len_ >= kTwoPi) return true;
    if (len_ <= kPi) return cross(s, w) >= -eps && cross(w, e) >= -eps;
    return !(cross(e, w) > eps && cross(w, s) > eps);
  };
  Vec3 n = normal();
  for (int k = 0; k < 3; ++k) {
    double vx = e1_[k], vy = e2_[k], vn = std::hypot(vx, vy), amp = r_ * vn;
    double va = r_ * (vx * s.x + vy * s.y), vb = r_ * (vx * e.x + vy * e.y);
    double tmax = std::max(va, vb), tmin = std::min(va, vb);
    if (vn > 0.0) {
      if (inside(V2{vx / vn, vy / vn})) tmax = amp;
      if (inside(V2{-vx / vn, -vy / vn})) tmin = -amp;
    }
    double rz = kappa_ * len_ * n[k];
    lo[k] = c_[k] + tmin + std::min(0.0, rz);
    hi[k] = c_[k] + tmax + std::max(0.0, rz);
  }
  return true;
}

// Chords of equal angle with sagitta R (1 - cos(step / 2)) <= tol; the helix's
// rise is linear in u, so its chords deviate only in the plane as well.
std::vector<Vec3> Arc::polyline(double tol) const {
  double step = tol > 0.0 && tol < r_ ? 2.0 * std::acos(1.0 - tol / r_) : kPi / 2.0;
  step = std::min(step, kPi / 2.0);
  double n = std::clamp(std::ceil(len_ / step), 1.0, 1e7);
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  for (double i = 0; i <= n; ++i) out.push_back(point(i == n ? len_ : len_ * (i / n)));
  return out;
}

}  // namespace

namespace detail {
std::unique_ptr<Curve> makeSpiral(const ArcSpec& s);  // spiral.cpp
}

std::unique_ptr<Curve> makeArc(const ArcSpec& s) {
  if (!s.center.allFinite()) throw GeometryError("center must be finite", "center");
  if (!(std::isfinite(s.radius) && s.radius > 0.0))
    throw GeometryError("radius must be > 0 (got " + detail::num(s.radius) + ")", "radius");
  if (!std::isfinite(s.start)) throw GeometryError("start angle must be finite", "start");
  if (!(std::isfinite(s.sweep) && s.sweep != 0.0))
    throw GeometryError("sweep must be nonzero (got " + detail::num(s.sweep) + ")", "sweep");
  if (!std::isfinite(s.rise)) throw GeometryError("rise must be finite", "rise");
  if (!(std::isfinite(s.endRadius) && s.endRadius >= 0.0))
    throw GeometryError("end radius must be >= 0 (got " + detail::num(s.endRadius) + ")", "end_radius");
  if (!s.e1.allFinite() || !s.e2.allFinite() || std::fabs(s.e1.norm() - 1.0) > 1e-9 ||
      std::fabs(s.e2.norm() - 1.0) > 1e-9 || std::fabs(s.e1.dot(s.e2)) > 1e-9)
    throw GeometryError("plane axes e1 and e2 must be orthonormal", "plane");
  ArcSpec exact = s;
  // Remove the last rounding of the axes so the frame is orthonormal to 1 ulp.
  exact.e1 = s.e1.normalized();
  exact.e2 = (s.e2 - s.e2.dot(exact.e1) * exact.e1).normalized();
  if (exact.endRadius > 0.0 && exact.endRadius != exact.radius) return detail::makeSpiral(exact);
  return std::make_unique<Arc>(exact);
}

}  // namespace cl::geo
