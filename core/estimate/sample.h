// What the estimators and controllers read: the state at one sample k (t = k T),
// and a recorded run as arrays (TraceView) that the batch evaluations walk. Below
// sim/ so that estimate/ and control/ need nothing from the simulation loop.
#pragma once

#include <cstddef>

#include "geometry/curve.h"

namespace cl {

using geo::Vec3;

struct SampleState {
  int k = 0;
  double t = 0.0;
  int naxes = 2;          // 2 (X, Y) or 3 (X, Y, Z); unused components are 0
  Vec3 ref = Vec3::Zero();     // reference knot point P*(k), mm
  Vec3 refVel = Vec3::Zero();  // reference velocity, mm/s
  Vec3 refAcc = Vec3::Zero();  // reference acceleration, mm/s^2
  double refU = 0.0;           // curve parameter of the reference point
  Vec3 pos = Vec3::Zero();     // measured tool position P(k), mm
  Vec3 vel = Vec3::Zero();     // measured tool velocity (backward difference), mm/s
  Vec3 err = Vec3::Zero();     // tracking error ref - pos, mm
  // The plant input commanded at sample k-1 (axis controller outputs plus the
  // contour controller's output correction, before saturation); 0 at k = 0 and
  // wherever no loop runs (batch evaluation of a recorded trace).
  Vec3 lastInput = Vec3::Zero();
};

// Recorded run data a batch evaluation reads (structure of arrays, one entry per sample).
struct TraceView {
  std::size_t n = 0;
  int naxes = 2;
  double T = 1e-3;
  const double* t = nullptr;
  const double* ref[3] = {nullptr, nullptr, nullptr};
  const double* refVel[3] = {nullptr, nullptr, nullptr};
  const double* refAcc[3] = {nullptr, nullptr, nullptr};
  const double* refU = nullptr;
  const double* pos[3] = {nullptr, nullptr, nullptr};  // measured positions
  SampleState sample(std::size_t k) const;
  // The same as sample(k), written into `s`: what EstimatorBase::runBatch uses,
  // inline. Each vector is built in registers and stored whole, so that the model
  // reading it back right away gets it by store forwarding (element-wise stores
  // followed by a vector load stall for many cycles).
  void fill(std::size_t k, SampleState& s) const {
    auto at = [&](const double* const* arr, int a) { return a < naxes ? arr[a][k] : 0.0; };
    auto back = [&](int a) { return a < naxes && k > 0 ? (pos[a][k] - pos[a][k - 1]) / T : 0.0; };
    s.k = static_cast<int>(k);
    s.t = t[k];
    s.naxes = naxes;
    const Vec3 r(at(ref, 0), at(ref, 1), at(ref, 2));
    const Vec3 p(at(pos, 0), at(pos, 1), at(pos, 2));
    s.ref = r;
    s.pos = p;
    s.err = r - p;
    s.refVel = Vec3(at(refVel, 0), at(refVel, 1), at(refVel, 2));
    s.refAcc = Vec3(at(refAcc, 0), at(refAcc, 1), at(refAcc, 2));
    s.vel = Vec3(back(0), back(1), back(2));
    s.refU = refU[k];
  }
};

}  // namespace cl
