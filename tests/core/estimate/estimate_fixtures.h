// Synthetic runs for the contour-error models: knot points along a curve at a
// constant feed and a tool that lags along the path and sits off it by a chosen
// amount, so that the true contour error is known.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "estimate/contour_estimator.h"
#include "geometry/curves.h"

namespace cl::test {

// The real signed error exactly as simulation.cpp computes it (SPEC section 9).
inline double realSigned(const geo::Curve& c, const Vec3& p) {
  geo::Nearest nr = c.nearest(p);
  Vec3 tq = c.tangent(nr.u);
  Vec3 toPath = nr.point - p;
  double side = toPath.x() * -tq.y() + toPath.y() * tq.x();
  return side < 0 ? -nr.distance : nr.distance;
}

// Reference velocity and acceleration at u for a constant feed, as the
// interpolator gives them: v t and v^2 kappa N.
inline void referenceDerivatives(const geo::Curve& c, double u, double feed, Vec3& vel, Vec3& acc) {
  Vec3 q, d1, d2;
  c.eval(u, q, d1, d2);
  const double n1 = d1.norm();
  const Vec3 t1 = d1 / n1;
  vel = feed * t1;
  acc = feed * feed * (d2 - d2.dot(t1) * t1) / (n1 * n1);
}

struct SyntheticRun {
  std::vector<SampleState> samples;
  std::vector<Vec3> knots;
  std::vector<double> knotU;
};

// Knot k at arc length feed * k * T; the tool at arc length s_k - lag(k) (>= 0),
// moved off the path by offset(k) along the XY left normal there and by
// zOffset(k) along z.
inline SyntheticRun makeRun(const geo::Curve& c, double feed, double T, int n,
                            const std::function<double(int)>& lag,
                            const std::function<double(int)>& offset,
                            const std::function<double(int)>& zOffset = nullptr, int naxes = 2) {
  SyntheticRun r;
  Vec3 prev = c.start();
  for (int k = 0; k < n; ++k) {
    SampleState s;
    s.k = k;
    s.t = k * T;
    s.naxes = naxes;
    double sRef = std::min(c.length(), feed * k * T);
    s.refU = c.paramAt(sRef);
    s.ref = c.point(s.refU);
    referenceDerivatives(c, s.refU, feed, s.refVel, s.refAcc);
    if (sRef >= c.length()) {  // the reference has stopped at the end
      s.refVel.setZero();
      s.refAcc.setZero();
    }
    double sTool = std::clamp(sRef - lag(k), 0.0, c.length());
    double uTool = c.paramAt(sTool);
    Vec3 t = c.tangent(uTool);
    Vec3 nxy(-t.y(), t.x(), 0.0);
    if (nxy.norm() > 0) nxy.normalize();
    s.pos = c.point(uTool) + offset(k) * nxy;
    if (zOffset) s.pos.z() += zOffset(k);
    s.vel = k > 0 ? Vec3((s.pos - prev) / T) : Vec3::Zero();
    prev = s.pos;
    s.err = s.ref - s.pos;
    r.samples.push_back(s);
    r.knots.push_back(s.ref);
    r.knotU.push_back(s.refU);
  }
  return r;
}

inline EstimatorContext contextFor(const geo::Curve& c, const SyntheticRun& r, int naxes = 2, double T = 1e-3) {
  EstimatorContext ctx;
  ctx.curve = &c;
  ctx.T = T;
  ctx.naxes = naxes;
  ctx.knots = &r.knots;
  ctx.knotU = &r.knotU;
  return ctx;
}

inline std::unique_ptr<ContourEstimator> make(const std::string& name) {
  const ModelDesc* d = findModel(estimatorDescs(), name);
  return makeEstimator(ModelConfig{name, defaultValues(*d)});
}

}  // namespace cl::test
