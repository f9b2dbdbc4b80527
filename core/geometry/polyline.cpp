// Straight segments through points P_0..P_N with sharp corners.
// Parameter: u in [0, N]; segment i is u in [i, i + 1], p = P_i + (u - i)(P_{i+1} - P_i).
#include <algorithm>
#include <cmath>

#include "geometry/box_tree.h"
#include "geometry/curves.h"
#include "geometry/numeric.h"

namespace cl::geo {

namespace {

using detail::Best;

class Polyline final : public Curve {
 public:
  explicit Polyline(std::vector<Vec3> pts) : p_(std::move(pts)) {
    std::size_t n = nseg();
    cum_.resize(n + 1);
    cum_[0] = 0.0;
    for (std::size_t i = 0; i < n; ++i) cum_[i + 1] = cum_[i] + (p_[i + 1] - p_[i]).norm();
    dim_ = 2;
    for (const Vec3& x : p_)
      if (x.z() != 0.0) dim_ = 3;
    tree_.build(n, 4, [&](std::uint32_t i, Vec3& lo, Vec3& hi) {
      lo = p_[i].cwiseMin(p_[i + 1]);
      hi = p_[i].cwiseMax(p_[i + 1]);
    });
  }

  std::string_view kind() const override { return "polyline"; }
  std::unique_ptr<Curve> clone() const override { return std::make_unique<Polyline>(*this); }
  int dim() const override { return dim_; }
  double u0() const override { return 0.0; }
  double u1() const override { return static_cast<double>(nseg()); }

  Vec3 point(double u) const override {
    double t;
    std::size_t i = locate(u, t);
    if (t <= 0.0) return p_[i];
    if (t >= 1.0) return p_[i + 1];
    return p_[i] + t * (p_[i + 1] - p_[i]);
  }
  void eval(double u, Vec3& p, Vec3& d1, Vec3& d2) const override {
    double t;
    std::size_t i = locate(u, t);
    p = point(u);
    d1 = p_[i + 1] - p_[i];
    d2.setZero();
  }

  double length() const override { return cum_.back(); }
  double lengthAt(double u) const override {
    double t;
    std::size_t i = locate(u, t);
    return cum_[i] + t * (cum_[i + 1] - cum_[i]);
  }
  double paramAt(double s) const override {
    if (!(s > 0.0)) return 0.0;
    if (s >= cum_.back()) return u1();
    std::size_t i = static_cast<std::size_t>(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin()) - 1;
    i = std::min(i, nseg() - 1);
    double t = (s - cum_[i]) / (cum_[i + 1] - cum_[i]);
    return static_cast<double>(i) + std::clamp(t, 0.0, 1.0);
  }

  Nearest nearest(const Vec3& q) const override { return search(q, detail::kInf, 0.0, false); }
  Nearest nearestFrom(const Vec3& q, double uHint) const override {
    return search(q, detail::kInf, uHint, true);
  }
  Nearest nearestWithin(const Vec3& q, double radius) const override { return search(q, radius, 0.0, false); }

  bool bounds(Vec3& lo, Vec3& hi) const override { return tree_.rootBox(lo, hi); }
  std::vector<double> corners() const override {
    std::vector<double> out;
    for (std::size_t i = 1; i < nseg(); ++i) {
      Vec3 a = (p_[i] - p_[i - 1]).normalized(), b = (p_[i + 1] - p_[i]).normalized();
      if (a.dot(b) < 1.0 - 1e-12) out.push_back(static_cast<double>(i));
    }
    return out;
  }
  std::vector<Vec3> polyline(double) const override { return p_; }

 private:
  std::size_t nseg() const { return p_.size() - 1; }

  std::size_t locate(double u, double& t) const {
    double n = static_cast<double>(nseg());
    double c = std::clamp(u, 0.0, n);
    if (std::isnan(c)) c = 0.0;
    double f = std::min(std::floor(c), n - 1.0);
    t = c - f;
    return static_cast<std::size_t>(f);
  }

  // Exact projection onto segment i; a corner is reached by clamping.
  void segment(std::size_t i, const Vec3& q, Best& best) const {
    const Vec3& a = p_[i];
    Vec3 d = p_[i + 1] - a;
    double t = std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    Vec3 x = t <= 0.0 ? a : (t >= 1.0 ? p_[i + 1] : Vec3(a + t * d));
    best.offer(static_cast<double>(i) + t, x, q);
  }

  // Branch and bound over the segment tree; when tracking, the hint's segment and
  // its neighbours go first so the radius is already tight at the root.
  Nearest search(const Vec3& q, double radius, double pref, bool tracked) const {
    if (!q.allFinite()) return Nearest{0.0, p_[0], std::numeric_limits<double>::quiet_NaN()};
    Best best(pref);
    std::size_t lo = 1, hi = 0;  // already solved segments [lo, hi]
    if (tracked) {
      double t;
      std::size_t i = locate(pref, t);
      lo = i > 0 ? i - 1 : 0;
      hi = std::min(i + 1, nseg() - 1);
      for (std::size_t j = lo; j <= hi; ++j) segment(j, q, best);
    }
    double r = std::min(radius, best.n.distance);
    tree_.query(q, r, [&](std::uint32_t j, double& rad) {
      if (j >= lo && j <= hi) return;
      segment(j, q, best);
      rad = std::min(rad, best.n.distance);
    });
    if (best.n.distance == detail::kInf) best.n.u = 0.0;
    return best.n;
  }

  std::vector<Vec3> p_;
  std::vector<double> cum_;
  int dim_ = 2;
  detail::BoxTree tree_;
};

}  // namespace

std::unique_ptr<Curve> makePolyline(const std::vector<Vec3>& points) {
  if (points.size() < 2)
    throw GeometryError("points: a polyline needs at least 2 points (got " + std::to_string(points.size()) + ")",
                        "points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite())
      throw GeometryError("points[" + std::to_string(i) + "] must be finite", "points", static_cast<int>(i));
    if (i > 0 && points[i] == points[i - 1])
      throw GeometryError("points[" + std::to_string(i) + "] repeats points[" + std::to_string(i - 1) + "]",
                          "points", static_cast<int>(i));
    // Shorter segments would make the projection's |d|^2 underflow.
    if (i > 0 && (points[i] - points[i - 1]).norm() < 1e-12)
      throw GeometryError("points[" + std::to_string(i) + "] is only " +
                              detail::num((points[i] - points[i - 1]).norm()) + " mm from points[" +
                              std::to_string(i - 1) + "]",
                          "points", static_cast<int>(i));
  }
  return std::make_unique<Polyline>(points);
}

}  // namespace cl::geo
