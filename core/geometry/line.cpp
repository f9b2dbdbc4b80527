// Straight line from a to b, u in [0, 1]: p(u) = a + u (b - a).
#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/curves.h"
#include "geometry/numeric.h"

namespace cl::geo {

namespace {

class Line final : public Curve {
 public:
  Line(const Vec3& a, const Vec3& b) : a_(a), b_(b), len_((b - a).norm()) {}

  std::string_view kind() const override { return "line"; }
  std::unique_ptr<Curve> clone() const override { return std::make_unique<Line>(*this); }
  int dim() const override { return a_.z() == 0.0 && b_.z() == 0.0 ? 2 : 3; }
  double u0() const override { return 0.0; }
  double u1() const override { return 1.0; }

  Vec3 point(double u) const override {
    if (u <= 0.0) return a_;
    if (u >= 1.0) return b_;
    return a_ + u * (b_ - a_);
  }
  void eval(double u, Vec3& p, Vec3& d1, Vec3& d2) const override {
    p = point(u);
    d1 = b_ - a_;
    d2.setZero();
  }

  double length() const override { return len_; }
  double lengthAt(double u) const override { return std::clamp(u, 0.0, 1.0) * len_; }
  double paramAt(double s) const override { return std::clamp(s / len_, 0.0, 1.0); }

  // Orthogonal projection, clamped to the ends (seed 002 eq 3 has the one root
  // t = (q - a).d / |d|^2 on a line).
  Nearest nearest(const Vec3& q) const override {
    Vec3 d = b_ - a_;
    double t = std::clamp((q - a_).dot(d) / d.squaredNorm(), 0.0, 1.0);
    Vec3 p = point(t);
    return Nearest{std::isnan(t) ? 0.0 : t, p, (p - q).norm()};
  }

  bool bounds(Vec3& lo, Vec3& hi) const override {
    lo = a_.cwiseMin(b_);
    hi = a_.cwiseMax(b_);
    return true;
  }
  std::vector<Vec3> polyline(double) const override { return {a_, b_}; }

 private:
  Vec3 a_, b_;
  double len_;
};

}  // namespace

std::unique_ptr<Curve> makeLine(const Vec3& from, const Vec3& to) {
  if (!from.allFinite()) throw GeometryError("from must be finite", "from");
  if (!to.allFinite()) throw GeometryError("to must be finite", "to");
  double len = (to - from).norm();
  if (len == 0.0) throw GeometryError("to equals from: a line needs two different points", "to");
  // Shorter lines would make the projection's |d|^2 underflow.
  if (len < 1e-12)
    throw GeometryError("to is only " + detail::num(len) + " mm from from: a line needs at least 1e-12 mm", "to");
  return std::make_unique<Line>(from, to);
}

}  // namespace cl::geo
