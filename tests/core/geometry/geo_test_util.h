// Independent references for the geometry tests: a dense brute-force nearest
// point (uses only Curve::point), an adaptive Gauss-Kronrod integrator, a zoo of
// curves of every type and a random query generator.
#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "geometry/curves.h"

namespace cl::geo::test {

struct NamedCurve {
  std::string name;
  std::shared_ptr<const Curve> curve;
};
inline void PrintTo(const NamedCurve& c, std::ostream* os) { *os << c.name; }

// One or more curves of every path type, including the hard ones: closed Bezier,
// multi-turn circle and helix, involute spiral, polyline corners, composite joints.
std::vector<NamedCurve> curveZoo();

// The NURBS circle of degree 2 with 9 control points and weights 1, sqrt(2)/2, ...
std::unique_ptr<Curve> nurbsCircle(const Vec3& c, double r);

// Brute force: samples the curve every `step` mm of arc length (at least 20000
// samples, corners included), then refines every sampled local minimum that could
// hold the global one by golden-section search on |point(u) - q|.
class BruteForce {
 public:
  explicit BruteForce(const Curve& c, double step = 0.02);
  Nearest operator()(const Vec3& q) const;

 private:
  const Curve& c_;
  std::vector<double> us_;
  std::vector<Vec3> pts_;
  double hmax_ = 0;
};
Nearest bruteNearest(const Curve& c, const Vec3& q, double step = 0.02);

// Adaptive 7/15-point Gauss-Kronrod quadrature to `tol` absolute.
double adaptiveIntegral(const std::function<double(double)>& f, double a, double b, double tol);

// Arc length from u0 to u by adaptive quadrature of |C'| between corners.
double referenceLength(const Curve& c, double u);

// Query points: near the curve (a point of the curve plus an offset of up to
// `near` mm) and far (inside the box grown by its size, and 1e4 mm away).
std::vector<Vec3> queryPoints(const Curve& c, std::mt19937& rng, int nNear, int nFar, double near);

}  // namespace cl::geo::test
