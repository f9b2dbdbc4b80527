// The toolpath interface: a parametric curve in 2-D or 3-D with derivatives,
// exact arc length and an exact (global) nearest-point query.
//
// Curves are immutable after construction, so every const method may be called
// from several threads at once. Per-run state (the parameter tracked from one
// sample to the next) lives in NearestTracker, not in the curve.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // Vec3::cross and friends are defined here

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cl::geo {

using Vec3 = Eigen::Vector3d;

// Invalid geometry (degenerate line, zero radius, bad knot vector, weight <= 0 ...).
// `key` names the offending input field as the JSON scenario spells it ("knots",
// "weights", "radius", "points") and `index` the item (-1 = the whole field), so
// the scenario reader can point at the exact place in the file.
class GeometryError : public std::invalid_argument {
 public:
  GeometryError(const std::string& message, std::string key = {}, int index = -1)
      : std::invalid_argument(message), key_(std::move(key)), index_(index) {}
  const std::string& key() const { return key_; }
  int index() const { return index_; }

 private:
  std::string key_;
  int index_;
};

struct Nearest {
  double u = 0.0;      // curve parameter of the nearest point
  Vec3 point = Vec3::Zero();
  double distance = 0.0;  // >= 0
};

// Per-move data of paths read from files (G-code, DXF): what kind of move a piece
// of the path is and where it came from.
struct SegmentInfo {
  enum class Kind { Feed, Rapid } kind = Kind::Feed;
  double feed_mm_s = 0.0;  // programmed feed; 0 = use the scenario's feed
  int sourceLine = 0;      // 1-based line in the source file; 0 = none
};

class Curve {
 public:
  virtual ~Curve() = default;
  Curve() = default;
  Curve(const Curve&) = default;
  Curve& operator=(const Curve&) = default;

  virtual std::string_view kind() const = 0;  // "line", "arc", "bezier", ...
  virtual std::unique_ptr<Curve> clone() const = 0;

  // 2 when every point has z == 0, else 3.
  virtual int dim() const = 0;

  // Parameter domain [u0, u1]; u increases in the direction of travel.
  virtual double u0() const = 0;
  virtual double u1() const = 0;

  virtual Vec3 point(double u) const = 0;
  // Point and first and second derivatives with respect to u.
  virtual void eval(double u, Vec3& p, Vec3& d1, Vec3& d2) const = 0;

  // Arc length: total, from u0 to u, and its inverse. Exact where a closed form
  // exists, otherwise by Gauss-Legendre quadrature to ~1e-12 relative.
  virtual double length() const = 0;
  virtual double lengthAt(double u) const = 0;
  virtual double paramAt(double s) const = 0;

  // The exact, global nearest point of the curve to q (the "real" contour error
  // is its distance).
  virtual Nearest nearest(const Vec3& q) const = 0;
  // The same answer, found fast when the previous answer `uHint` is close: a local
  // search around the hint whose result is proven global (or replaced by the
  // global search when it cannot be proven). Default: nearest(q).
  virtual Nearest nearestFrom(const Vec3& q, double uHint) const { (void)uHint; return nearest(q); }

  // nearest(q) when the nearest point is closer than `radius`; otherwise any answer
  // whose distance is >= radius (distance = +inf when nothing was searched). Lets a
  // composite skip the inside of a piece that cannot beat its current best.
  // Default: nearest(q).
  virtual Nearest nearestWithin(const Vec3& q, double radius) const {
    (void)radius;
    return nearest(q);
  }

  // An axis-aligned box that surely contains the whole curve (a proven bound, not
  // a sampled one). Returns false when the curve cannot give one; composites then
  // search such a piece for every query.
  virtual bool bounds(Vec3& lo, Vec3& hi) const {
    (void)lo;
    (void)hi;
    return false;
  }

  // Parameters where the tangent may jump (polyline corners, composite joints),
  // sorted, without the ends.
  virtual std::vector<double> corners() const { return {}; }

  // Per-move information for paths read from files; empty otherwise. The vector
  // is indexed like the pieces of a composite (see Composite).
  virtual const std::vector<SegmentInfo>* segments() const { return nullptr; }

  // --- helpers built on the virtual interface -------------------------------
  Vec3 start() const { return point(u0()); }
  Vec3 end() const { return point(u1()); }
  bool closed(double tol = 1e-9) const { return (start() - end()).norm() <= tol; }
  Vec3 tangent(double u) const;  // unit tangent (zero vector where undefined)
  // Curvature |r' x r''| / |r'|^3 (1/mm); 0 on straight pieces.
  double curvature(double u) const;
  // Signed curvature in XY (positive when turning left, i.e. counter-clockwise).
  double signedCurvatureXY(double u) const;
  // Points no further than `tol` (mm) from the curve, for drawing and export.
  // Corners are always included.
  virtual std::vector<Vec3> polyline(double tol) const;
};

// Tracks the nearest point along a run of tool positions (one per sample); holds
// the previous parameter. Cheap to create; one per simulation run.
class NearestTracker {
 public:
  explicit NearestTracker(const Curve& c) : curve_(&c), hint_(c.u0()) {}
  Nearest operator()(const Vec3& q) {
    Nearest n = first_ ? curve_->nearest(q) : curve_->nearestFrom(q, hint_);
    first_ = false;
    hint_ = n.u;
    return n;
  }
  void reset() { first_ = true; hint_ = curve_->u0(); }

 private:
  const Curve* curve_;
  double hint_;
  bool first_ = true;
};

}  // namespace cl::geo
