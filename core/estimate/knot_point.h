// Knot-point model of Joo, Lee, Lee & Jeon (seed 001 section IV, steps 0-6 and
// eqs 22-24; also seed 000 section 2.1). The interpolator's knot points P*(k) are
// kept in a memory of past knots; every sample the two knots nearest to the tool,
// P1* (the later) and P2* (the earlier), are found by a variable window that starts
// one knot after the previous P1* and walks back while the distance keeps falling
// (steps 1-3), then keeps the nearer neighbour of the nearest knot (steps 4-6). The
// window is 3 knots in steady state. The error is that of the tool from the line
// through the two knots (eqs 22-23):
//   E_c = [[sin^2, -sin cos], [-sin cos, cos^2]] e',  e' = P2* - P,
//   theta = the direction of travel P2* -> P1*,
// i.e. the part of e' across the line, and eps = e' . (-sin theta, cos theta). The
// printed eq 24 swaps sin and cos against eq 23 and fixes the sign with
// sgn(x2 - x1) on a principal-branch arctan; we keep eq 23's projection with the
// sign of SPEC section 9 (equal to eq 9 on a straight segment). Gains
// (-sin theta, cos theta) (Table 1). In 3-D the same line gives the vector across
// it (est::acrossLine).
//
// Start-up (step 0): at t = 0, P1* = P2* = P*(0), which has no direction, so the
// path tangent at the reference point stands in (the tangent model); at t = T,
// P1* = P*(0), P2* = P*(T). A knot equal to the previous one (the reference at
// rest, e.g. after the end of the path) carries no direction and is not stored.
// The window never reaches further back than `memory` knots.
#pragma once

#include <vector>

#include "estimate/contour_estimator.h"

namespace cl {

const ModelDesc& knotPointEstimatorDesc();

class KnotPointEstimator final : public EstimatorBase<KnotPointEstimator> {
 public:
  struct Params {  // bound to knotPointEstimatorDesc(), which reads its default here
    int memory = 1024;
  };
  KnotPointEstimator() : KnotPointEstimator(Params{}.memory) {}
  explicit KnotPointEstimator(int memory);
  static std::unique_ptr<ContourEstimator> make(const ParamValues& v);

  std::string_view name() const override { return "knot_point"; }
  void reset(const EstimatorContext& ctx) override;
  ContourEstimate estimate(const SampleState& s);

  // Knots whose distance to the tool was computed in the last sample (the window).
  int lastWindow() const { return window_; }
  // Indices (0 = first knot stored) of P1* and P2* of the last sample.
  long long lastP1() const { return p1_; }
  long long lastP2() const { return p2_; }
  long long knotsStored() const { return count_; }

 private:
  const Vec3& knot(long long i) const { return mem_[static_cast<std::size_t>(i) & mask_]; }
  double dist2(long long i, const Vec3& p) const { return (knot(i) - p).squaredNorm(); }

  const geo::Curve* curve_ = nullptr;
  int naxes_ = 2;
  long long memory_;
  std::vector<Vec3> mem_;  // ring buffer, size a power of two >= memory_
  std::size_t mask_ = 0;
  long long count_ = 0;    // knots stored since reset
  long long k_ = 0;        // index of the last P1* (seed 001 step 0: "k")
  long long p1_ = 0, p2_ = 0;
  bool started_ = false;   // past the t = T start-up case
  int window_ = 0;
};

extern template class EstimatorBase<KnotPointEstimator>;

}  // namespace cl
