// A sequence of curves joined end to start (G-code programs, DXF outlines,
// "composite" scenario paths).
// Parameter: piece i covers u in [i, i + 1], mapped linearly onto the piece's own
// domain [a_i, b_i]: piece u = a_i + (u - i)(b_i - a_i).
#include <algorithm>
#include <cmath>

#include "geometry/box_tree.h"
#include "geometry/curves.h"
#include "geometry/numeric.h"

namespace cl::geo {

namespace {

using detail::Best;
using detail::kInf;

class Composite final : public Curve {
 public:
  Composite(std::vector<std::unique_ptr<Curve>> pieces, std::vector<SegmentInfo> info)
      : pieces_(std::move(pieces)), info_(std::move(info)) {
    std::size_t n = pieces_.size();
    cum_.resize(n + 1);
    cum_[0] = 0.0;
    dim_ = 2;
    for (std::size_t i = 0; i < n; ++i) {
      cum_[i + 1] = cum_[i] + pieces_[i]->length();
      dim_ = std::max(dim_, pieces_[i]->dim());
    }
    // Pieces without a proven box get an infinite one: always searched.
    tree_.build(n, 4, [&](std::uint32_t i, Vec3& lo, Vec3& hi) {
      if (!pieces_[i]->bounds(lo, hi)) {
        lo = Vec3::Constant(-kInf);
        hi = Vec3::Constant(kInf);
      }
    });
  }
  Composite(const Composite& o)
      : Curve(o), info_(o.info_), cum_(o.cum_), tree_(o.tree_), dim_(o.dim_) {
    pieces_.reserve(o.pieces_.size());
    for (const auto& p : o.pieces_) pieces_.push_back(p->clone());
  }
  Composite& operator=(const Composite&) = delete;

  std::string_view kind() const override { return "composite"; }
  std::unique_ptr<Curve> clone() const override { return std::make_unique<Composite>(*this); }
  int dim() const override { return dim_; }
  double u0() const override { return 0.0; }
  double u1() const override { return static_cast<double>(pieces_.size()); }

  Vec3 point(double u) const override {
    double t;
    std::size_t i = locate(u, t);
    return pieces_[i]->point(local(i, t));
  }
  void eval(double u, Vec3& p, Vec3& d1, Vec3& d2) const override {
    double t;
    std::size_t i = locate(u, t);
    const Curve& c = *pieces_[i];
    c.eval(local(i, t), p, d1, d2);
    double s = c.u1() - c.u0();  // d(piece u)/du
    d1 *= s;
    d2 *= s * s;
  }

  double length() const override { return cum_.back(); }
  double lengthAt(double u) const override {
    double t;
    std::size_t i = locate(u, t);
    return cum_[i] + pieces_[i]->lengthAt(local(i, t));
  }
  double paramAt(double s) const override {
    if (!(s > 0.0)) return 0.0;
    if (s >= cum_.back()) return u1();
    std::size_t i = static_cast<std::size_t>(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin()) - 1;
    i = std::min(i, pieces_.size() - 1);
    return global(i, pieces_[i]->paramAt(s - cum_[i]));
  }

  Nearest nearest(const Vec3& q) const override { return search(q, kInf, 0.0, false); }
  Nearest nearestFrom(const Vec3& q, double uHint) const override { return search(q, kInf, uHint, true); }
  Nearest nearestWithin(const Vec3& q, double radius) const override { return search(q, radius, 0.0, false); }

  bool bounds(Vec3& lo, Vec3& hi) const override {
    return tree_.rootBox(lo, hi) && lo.allFinite() && hi.allFinite();
  }

  std::vector<double> corners() const override {
    std::vector<double> out;
    for (std::size_t i = 0; i < pieces_.size(); ++i) {
      const Curve& c = *pieces_[i];
      if (i > 0) {
        Vec3 a = pieces_[i - 1]->tangent(pieces_[i - 1]->u1()), b = c.tangent(c.u0());
        if (a.dot(b) < 1.0 - 1e-12) out.push_back(static_cast<double>(i));
      }
      for (double x : c.corners()) out.push_back(global(i, x));
    }
    return out;
  }

  const std::vector<SegmentInfo>* segments() const override { return info_.empty() ? nullptr : &info_; }

  std::vector<Vec3> polyline(double tol) const override {
    std::vector<Vec3> out;
    for (const auto& p : pieces_) {
      std::vector<Vec3> part = p->polyline(tol);
      auto first = part.begin();
      if (!out.empty() && !part.empty() && part.front() == out.back()) ++first;
      out.insert(out.end(), first, part.end());
    }
    return out;
  }

 private:
  std::size_t locate(double u, double& t) const {
    double n = static_cast<double>(pieces_.size());
    double c = std::clamp(u, 0.0, n);
    if (std::isnan(c)) c = 0.0;
    double f = std::min(std::floor(c), n - 1.0);
    t = c - f;
    return static_cast<std::size_t>(f);
  }
  double local(std::size_t i, double t) const {
    const Curve& c = *pieces_[i];
    if (t <= 0.0) return c.u0();
    if (t >= 1.0) return c.u1();
    return c.u0() + t * (c.u1() - c.u0());
  }
  double global(std::size_t i, double pu) const {
    const Curve& c = *pieces_[i];
    double t = std::clamp((pu - c.u0()) / (c.u1() - c.u0()), 0.0, 1.0);
    return static_cast<double>(i) + t;
  }

  // The hint's piece is searched first (tracked, so it keeps to its branch), then
  // every piece whose box is closer than the best so far, each asked only for
  // answers inside that radius. The pieces' own searches are global, so the
  // minimum over them is the global one.
  Nearest search(const Vec3& q, double radius, double pref, bool tracked) const {
    if (!q.allFinite()) return Nearest{0.0, start(), std::numeric_limits<double>::quiet_NaN()};
    Best best(pref);
    std::size_t skip = pieces_.size();
    if (tracked) {
      double t;
      skip = locate(pref, t);
      Nearest r = pieces_[skip]->nearestFrom(q, local(skip, t));
      best.offer(global(skip, r.u), r.point, r.distance);
    }
    double rad0 = std::min(radius, best.n.distance);
    tree_.query(q, rad0, [&](std::uint32_t j, double& rad) {
      if (j == skip) return;
      Nearest r = pieces_[j]->nearestWithin(q, rad);
      best.offer(global(j, r.u), r.point, r.distance);
      rad = std::min(rad, best.n.distance);
    });
    if (best.n.distance == kInf) best.n.u = 0.0;
    return best.n;
  }

  std::vector<std::unique_ptr<Curve>> pieces_;
  std::vector<SegmentInfo> info_;
  std::vector<double> cum_;
  detail::BoxTree tree_;
  int dim_ = 2;
};

}  // namespace

std::unique_ptr<Curve> makeComposite(std::vector<std::unique_ptr<Curve>> pieces, std::vector<SegmentInfo> info,
                                     double gapTol) {
  if (pieces.empty()) throw GeometryError("segments: a composite needs at least one segment", "segments");
  if (!(gapTol >= 0.0) || !std::isfinite(gapTol))
    throw GeometryError("gap tolerance must be >= 0 (got " + detail::num(gapTol) + " mm)", "gap_tolerance_mm");
  if (!info.empty() && info.size() != pieces.size())
    throw GeometryError("segment info has " + std::to_string(info.size()) + " entries; it needs one per segment (" +
                            std::to_string(pieces.size()) + ")",
                        "segments");
  if (pieces.size() > 0xFFFFFFF0u) throw GeometryError("segments: too many segments", "segments");
  Vec3 prevEnd = Vec3::Zero();
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (!pieces[i]) throw GeometryError("segments[" + std::to_string(i) + "] is empty", "segments", static_cast<int>(i));
    if (i > 0) {
      double gap = (pieces[i]->start() - prevEnd).norm();
      if (!(gap <= gapTol))
        throw GeometryError("segments[" + std::to_string(i) + "] starts " + detail::num(gap) +
                                " mm away from the end of segments[" + std::to_string(i - 1) + "] (allowed gap " +
                                detail::num(gapTol) + " mm)",
                            "segments", static_cast<int>(i));
    }
    prevEnd = pieces[i]->end();
  }
  return std::make_unique<Composite>(std::move(pieces), std::move(info));
}

}  // namespace cl::geo
