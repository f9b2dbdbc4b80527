// Parabola y = a (x - h)^2 + k in the XY plane, travelled from x_from to x_to.
//
// Parameter: u = sigma x with sigma = sign(x_to - x_from), so u increases along
// travel in both directions: u in [sigma x_from, sigma x_to]. (For x_from < x_to
// this is simply u = x.)
#include <algorithm>
#include <cmath>

#include "geometry/curves.h"
#include "geometry/numeric.h"

namespace cl::geo {

namespace {

using detail::Best;

class Parabola final : public Curve {
 public:
  Parabola(double a, double h, double k, double xFrom, double xTo)
      : a_(a), h_(h), k_(k), sigma_(xTo > xFrom ? 1.0 : -1.0),
        u0_(sigma_ * xFrom), u1_(sigma_ * xTo), s0_(prim(xFrom - h)), len_(lengthAt(u1_)) {}

  std::string_view kind() const override { return "parabola"; }
  std::unique_ptr<Curve> clone() const override { return std::make_unique<Parabola>(*this); }
  int dim() const override { return 2; }
  double u0() const override { return u0_; }
  double u1() const override { return u1_; }

  Vec3 point(double u) const override {
    double x = sigma_ * std::clamp(u, u0_, u1_), X = x - h_;
    return Vec3(x, a_ * X * X + k_, 0.0);
  }
  void eval(double u, Vec3& p, Vec3& d1, Vec3& d2) const override {
    p = point(u);
    double X = p.x() - h_;
    d1 = Vec3(sigma_, sigma_ * 2.0 * a_ * X, 0.0);
    d2 = Vec3(0.0, 2.0 * a_, 0.0);
  }

  // Closed form: integral of sqrt(1 + (2 a X)^2) dX, see prim().
  double length() const override { return len_; }
  double lengthAt(double u) const override {
    double x = sigma_ * std::clamp(u, u0_, u1_);
    return sigma_ * (prim(x - h_) - s0_);
  }
  double paramAt(double s) const override {
    if (!(s > 0.0)) return u0_;
    if (s >= len_) return u1_;
    auto f = [&](double u, double& d) {
      double X = sigma_ * u - h_;
      d = std::sqrt(1.0 + 4.0 * a_ * a_ * X * X);
      return lengthAt(u) - s;
    };
    return detail::solveBracketed(f, u0_, u1_, -s, len_ - s);
  }

  // g(x) = |p(x) - q|^2 / 2 has g'(x) = F(X), X = x - h:
  //   F(X) = 2 a^2 X^3 + (1 + 2 a (k - qy)) X + (h - qx),
  // the cubic of the contour-error condition (seed 002 eq 4). Its turning points
  // are X = +-sqrt(-(1 + 2a(k - qy)) / (6 a^2)) in closed form, so its real roots
  // are isolated exactly: each increasing part of F that crosses zero holds one
  // minimum of g, polished to machine precision by bracketed Newton. The ends of
  // the range are the other candidates.
  Nearest nearest(const Vec3& q) const override { return search(q, u0_); }
  Nearest nearestFrom(const Vec3& q, double uHint) const override { return search(q, uHint); }

  bool bounds(Vec3& lo, Vec3& hi) const override {
    Vec3 pa = point(u0_), pb = point(u1_);
    lo = pa.cwiseMin(pb);
    hi = pa.cwiseMax(pb);
    double xl = std::min(pa.x(), pb.x()), xh = std::max(pa.x(), pb.x());
    if (h_ > xl && h_ < xh) {  // the vertex is inside the range
      lo.y() = std::min(lo.y(), k_);
      hi.y() = std::max(hi.y(), k_);
    }
    return true;
  }

 private:
  // Primitive of the speed: (2aX sqrt(1 + 4a^2X^2) + asinh(2aX)) / (4a); X when a = 0.
  double prim(double X) const {
    if (a_ == 0.0) return X;
    double t = 2.0 * a_ * X;
    return (t * std::sqrt(1.0 + t * t) + std::asinh(t)) / (4.0 * a_);
  }

  Nearest search(const Vec3& q, double pref) const {
    if (!q.allFinite()) return Nearest{u0_, point(u0_), std::numeric_limits<double>::quiet_NaN()};
    Best best(pref);
    best.offer(u0_, point(u0_), q);
    best.offer(u1_, point(u1_), q);
    double xl = std::min(sigma_ * u0_, sigma_ * u1_) - h_, xh = std::max(sigma_ * u0_, sigma_ * u1_) - h_;
    double c1 = 1.0 + 2.0 * a_ * (k_ - q.y()), c0 = h_ - q.x(), c3 = 2.0 * a_ * a_;
    auto F = [&](double X, double& d) {
      d = 3.0 * c3 * X * X + c1;
      return (c3 * X * X + c1) * X + c0;
    };
    auto tryPart = [&](double lo, double hi) {  // F increasing on [lo, hi]
      lo = std::max(lo, xl);
      hi = std::min(hi, xh);
      if (!(hi > lo)) return;
      double d, flo = F(lo, d), fhi = F(hi, d);
      if (flo <= 0.0 && fhi >= 0.0 && (flo < 0.0 || fhi > 0.0)) {
        double X = detail::solveBracketed(F, lo, hi, flo, fhi);
        double u = sigma_ * (X + h_);
        best.offer(u, point(u), q);
      }
    };
    if (c3 > 0.0 && c1 < 0.0) {
      double xt = std::sqrt(-c1 / (3.0 * c3));  // F'(X) = 3 c3 X^2 + c1 = 0
      tryPart(-detail::kInf, -xt);
      tryPart(xt, detail::kInf);
    } else {
      tryPart(-detail::kInf, detail::kInf);
    }
    return best.n;
  }

  double a_, h_, k_, sigma_, u0_, u1_, s0_, len_;
};

}  // namespace

std::unique_ptr<Curve> makeParabola(double a, double h, double k, double xFrom, double xTo) {
  if (!std::isfinite(a)) throw GeometryError("a must be finite", "a");
  if (!std::isfinite(h)) throw GeometryError("h must be finite", "h");
  if (!std::isfinite(k)) throw GeometryError("k must be finite", "k");
  if (!std::isfinite(xFrom)) throw GeometryError("x_from must be finite", "x_from");
  if (!std::isfinite(xTo)) throw GeometryError("x_to must be finite", "x_to");
  if (xFrom == xTo) throw GeometryError("x_to equals x_from: the parabola needs an x range", "x_to");
  return std::make_unique<Parabola>(a, h, k, xFrom, xTo);
}

}  // namespace cl::geo
