#include "geometry/spline_curve.h"

#include <algorithm>
#include <cmath>

#include "geometry/arc_length.h"
#include "geometry/box_tree.h"
#include "geometry/numeric.h"

namespace cl::geo::detail {

namespace {

Vec3 euclid(const Vec4& h) { return h.head<3>() / h.w(); }

// True when the piece's control polygon is far from flat: it turns by more than
// ~60 degrees in total, or an inner control point is off the chord by more than a
// quarter of the chord. Such pieces get halved before the tree is built.
bool needsSplit(const Vec4* cp, int p) {
  Vec3 a = euclid(cp[0]), b = euclid(cp[p]);
  double chord = (b - a).norm(), dev = 0.0, turn = 0.0;
  Vec3 prevLeg = Vec3::Zero();
  for (int i = 1; i <= p; ++i) {
    Vec3 x = euclid(cp[i]), leg = x - euclid(cp[i - 1]);
    if (i < p) {
      Vec3 d = b - a;
      double t = chord > 0.0 ? std::clamp((x - a).dot(d) / (chord * chord), 0.0, 1.0) : 0.0;
      dev = std::max(dev, (a + t * d - x).norm());
    }
    if (leg.norm() > 0.0 && prevLeg.norm() > 0.0)
      turn += std::acos(std::clamp(leg.normalized().dot(prevLeg.normalized()), -1.0, 1.0));
    if (leg.norm() > 0.0) prevLeg = leg;
  }
  return turn > 1.05 || dev > 0.25 * chord;
}

class SplineCurve final : public Curve {
 public:
  SplineCurve(std::string kind, int degree, bool rational, std::vector<double> breaks, std::vector<Vec4> cp)
      : kind_(std::move(kind)), p_(degree), rational_(rational), ua_(std::move(breaks)), cp_(std::move(cp)) {
    subdivide();
    std::size_t n = pieces();
    dim_ = 2;
    for (const Vec4& h : cp_)
      if (h.z() != 0.0) dim_ = 3;
    tree_.build(n, 1, [&](std::uint32_t k, Vec3& lo, Vec3& hi) {
      lo = Vec3::Constant(kInf);
      hi = Vec3::Constant(-kInf);
      for (int i = 0; i <= p_; ++i) {  // convex hull property (weights > 0)
        Vec3 x = euclid(cp_[k * (p_ + 1) + i]);
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
      }
    });
    // The table walks the pieces in order: the hinted speed finds each node's piece
    // without a binary search over all of them (a million-point B-spline).
    std::size_t hint = 0;
    arc_.build([this, &hint](double u) { return speed(u, hint); }, ua_);
    for (std::size_t k = 1; k < n; ++k) {
      Vec3 pl, dl, pr, dr;
      bezierEval(piece(k - 1), p_, 1.0, pl, &dl, nullptr);
      bezierEval(piece(k), p_, 0.0, pr, &dr, nullptr);
      if (dl.norm() > 0.0 && dr.norm() > 0.0 && dl.normalized().dot(dr.normalized()) < 1.0 - 1e-12)
        corners_.push_back(ua_[k]);
    }
  }

  std::string_view kind() const override { return kind_; }
  std::unique_ptr<Curve> clone() const override { return std::make_unique<SplineCurve>(*this); }
  int dim() const override { return dim_; }
  double u0() const override { return ua_.front(); }
  double u1() const override { return ua_.back(); }

  Vec3 point(double u) const override {
    double t;
    std::size_t k = locate(u, t);
    return bezierPoint(piece(k), p_, t);
  }
  void eval(double u, Vec3& p, Vec3& d1, Vec3& d2) const override {
    double t;
    std::size_t k = locate(u, t);
    bezierEval(piece(k), p_, t, p, &d1, &d2);
    double inv = 1.0 / (ua_[k + 1] - ua_[k]);  // dt/du
    d1 *= inv;
    d2 *= inv * inv;
  }

  double length() const override { return arc_.total(); }
  // The speed callbacks remember the piece of their last call (a local of this
  // call, so the curve stays immutable): quadrature nodes rarely leave it.
  double lengthAt(double u) const override {
    std::size_t k = 0;
    return arc_.lengthAt([this, &k](double v) { return speed(v, k); }, u);
  }
  double paramAt(double s) const override {
    std::size_t k = 0;
    return arc_.paramAt([this, &k](double v) { return speed(v, k); }, s);
  }

  Nearest nearest(const Vec3& q) const override { return search(q, kInf, u0(), false); }
  Nearest nearestFrom(const Vec3& q, double uHint) const override { return search(q, kInf, uHint, true); }
  Nearest nearestWithin(const Vec3& q, double radius) const override { return search(q, radius, u0(), false); }

  bool bounds(Vec3& lo, Vec3& hi) const override { return tree_.rootBox(lo, hi); }
  std::vector<double> corners() const override { return corners_; }
  std::vector<Vec3> polyline(double tol) const override { return adaptivePolyline(*this, tol, ua_, 2); }

 private:
  std::size_t pieces() const { return ua_.size() - 1; }
  const Vec4* piece(std::size_t k) const { return cp_.data() + k * static_cast<std::size_t>(p_ + 1); }

  std::size_t locate(double u, double& t) const {
    std::size_t n = pieces();
    std::size_t k = static_cast<std::size_t>(std::upper_bound(ua_.begin(), ua_.end(), u) - ua_.begin());
    k = k == 0 ? 0 : std::min(k - 1, n - 1);
    t = std::clamp((u - ua_[k]) / (ua_[k + 1] - ua_[k]), 0.0, 1.0);
    if (std::isnan(t)) t = 0.0;
    return k;
  }

  double speed(double u) const {
    Vec3 p, d1, d2;
    eval(u, p, d1, d2);
    return d1.norm();
  }
  double speed(double u, std::size_t& k) const {
    if (!(u >= ua_[k] && u <= ua_[k + 1])) {
      double t;
      k = locate(u, t);
    }
    double h = ua_[k + 1] - ua_[k];
    Vec3 p, d1;
    bezierEval(piece(k), p_, std::clamp((u - ua_[k]) / h, 0.0, 1.0), p, &d1, nullptr);
    return d1.norm() / h;
  }

  double paramOf(std::size_t k, double t) const {
    if (t <= 0.0) return ua_[k];
    if (t >= 1.0) return ua_[k + 1];
    return ua_[k] + t * (ua_[k + 1] - ua_[k]);
  }

  // Branch and bound over the pieces: the hint's piece first (when tracking),
  // then every piece whose box is closer than the best distance so far. Each piece
  // is solved exactly (bezierNearest), so the minimum over the visited pieces is
  // the global one; the tree only proves which pieces can be skipped.
  Nearest search(const Vec3& q, double radius, double pref, bool tracked) const {
    if (!q.allFinite()) return Nearest{u0(), start(), std::numeric_limits<double>::quiet_NaN()};
    Best best(pref);
    std::size_t skip = pieces();
    auto solve = [&](std::size_t k) {
      PieceHit h = bezierNearest(piece(k), p_, rational_, q);
      best.offer(paramOf(k, h.t), h.point, h.distance);
    };
    if (tracked) {
      double t;
      skip = locate(pref, t);
      solve(skip);
    }
    double r = std::min(radius, best.n.distance);
    tree_.query(q, r, [&](std::uint32_t k, double& rad) {
      if (k == skip) return;
      solve(k);
      rad = std::min(rad, best.n.distance);
    });
    if (best.n.distance == kInf) best.n.u = u0();
    return best.n;
  }

  void subdivide() {
    std::vector<double> ua{ua_.front()};
    std::vector<Vec4> cp;
    std::vector<Vec4> left(p_ + 1), right(p_ + 1);
    struct Job {
      std::vector<Vec4> c;
      double a, b;
      int depth;
    };
    for (std::size_t k = 0; k + 1 < ua_.size(); ++k) {
      std::vector<Job> stack{{std::vector<Vec4>(piece(k), piece(k) + p_ + 1), ua_[k], ua_[k + 1], 0}};
      while (!stack.empty()) {
        Job j = std::move(stack.back());
        stack.pop_back();
        if (j.depth < 6 && needsSplit(j.c.data(), p_)) {
          bezierSplit(j.c.data(), p_, 0.5, left.data(), right.data());
          double m = 0.5 * (j.a + j.b);
          stack.push_back({right, m, j.b, j.depth + 1});
          stack.push_back({left, j.a, m, j.depth + 1});
          continue;
        }
        cp.insert(cp.end(), j.c.begin(), j.c.end());
        ua.push_back(j.b);
      }
    }
    ua_ = std::move(ua);
    cp_ = std::move(cp);
  }

  std::string kind_;
  int p_;
  bool rational_;
  int dim_ = 2;
  std::vector<double> ua_;
  std::vector<Vec4> cp_;
  BoxTree tree_;
  ArcLengthTable arc_;
  std::vector<double> corners_;
};

}  // namespace

std::unique_ptr<Curve> makeSplineCurve(std::string kind, int degree, bool rational, std::vector<double> breaks,
                                       std::vector<Vec4> cp) {
  return std::make_unique<SplineCurve>(std::move(kind), degree, rational, std::move(breaks), std::move(cp));
}

}  // namespace cl::geo::detail
