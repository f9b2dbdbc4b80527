#include "estimate/knot_point.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "estimate/estimate_math.h"

namespace cl {

const ModelDesc& knotPointEstimatorDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "estimator";
    m.type = "knot_point";
    m.label = "Knot points (Joo et al.)";
    m.doc = "Distance to the line through the two knot points nearest to the tool, found by a "
            "variable window over past knots (seed 001 section IV, eqs 22-24); 2-D and 3-D.";
    m.params = {
        ParamDesc::integer(&KnotPointEstimator::Params::memory, "memory", "Knot memory", KnotPointEstimator::Params{}.memory, 3, 1 << 22,
                           "Past knot points kept (seed 001 step 1); the window never searches further back."),
    };
    return m;
  }();
  return d;
}

KnotPointEstimator::KnotPointEstimator(int memory) : memory_(std::max(3, memory)) {
  std::size_t size = 4;
  while (size < static_cast<std::size_t>(memory_)) size <<= 1;
  mem_.assign(size, Vec3::Zero());
  mask_ = size - 1;
}

std::unique_ptr<ContourEstimator> KnotPointEstimator::make(const ParamValues& v) {
  return std::make_unique<KnotPointEstimator>(paramsFrom<Params>(knotPointEstimatorDesc(), v).memory);
}

void KnotPointEstimator::reset(const EstimatorContext& ctx) {
  if (!ctx.curve) throw std::invalid_argument("knot_point estimator: no path");
  curve_ = ctx.curve;
  naxes_ = ctx.naxes;
  count_ = 0;
  k_ = p1_ = p2_ = 0;
  started_ = false;
  window_ = 0;
}

ContourEstimate KnotPointEstimator::estimate(const SampleState& s) {
  // Step 1: store the current knot (a repeated knot carries no direction).
  if (count_ == 0 || knot(count_ - 1) != s.ref) {
    mem_[static_cast<std::size_t>(count_) & mask_] = s.ref;
    ++count_;
  }
  const Vec3& p = s.pos;
  if (count_ == 1) {
    // Step 0, t = 0: P1* = P2* = P*(0); no direction, use the path tangent.
    p1_ = p2_ = k_ = 0;
    window_ = 1;
    return est::acrossLine(knot(0) - p, est::referenceTangent(s, *curve_), naxes_);
  }
  if (!started_) {
    // Step 0, t = T: P1* = P*(0), P2* = P*(T); k points at P1*.
    started_ = true;
    p1_ = k_ = 0;
    p2_ = 1;
    window_ = 2;
    const Vec3 d = knot(1) - knot(0);
    return est::acrossLine(knot(1) - p, d / d.norm(), naxes_);
  }

  const long long newest = count_ - 1;
  const long long oldest = std::max(0LL, count_ - memory_);
  long long k = std::clamp(k_ + 1, oldest, newest);  // step 1
  double dUp = dist2(k, p);   // dist(k + 1) once k is decremented
  double dUp2 = 0.0;          // dist(k + 2), known after the first step back
  bool haveUp2 = false;
  window_ = 1;
  // Distances are compared squared: same order, no square roots.
  for (;;) {
    if (k - 1 < oldest) {
      // The walk reached the oldest knot in memory: it is the nearest.
      p2_ = k;
      p1_ = std::min(k + 1, newest);
      break;
    }
    --k;  // step 2
    const double dk = dist2(k, p);
    ++window_;
    if (dUp - dk >= 0) {  // step 3: still getting closer going back
      dUp2 = dUp;
      haveUp2 = true;
      dUp = dk;
      continue;
    }
    // Step 4: P*(k + 1) is the nearest; keep the nearer of its neighbours.
    double dAhead = std::numeric_limits<double>::infinity();
    if (k + 2 <= newest) {
      if (haveUp2) {
        dAhead = dUp2;
      } else {
        dAhead = dist2(k + 2, p);
        ++window_;
      }
    }
    if (dk < dAhead) {  // step 5
      p1_ = k + 1;
      p2_ = k;
    } else {  // step 6
      p1_ = k + 2;
      p2_ = k + 1;
    }
    break;
  }
  k_ = p1_;
  if (p1_ == p2_) return est::acrossLine(knot(p2_) - p, est::referenceTangent(s, *curve_), naxes_);
  // seed 001 eqs 22-23: the line through P2* -> P1*, e' = P2* - P.
  const Vec3 d = knot(p1_) - knot(p2_);
  return est::acrossLine(knot(p2_) - p, d / d.norm(), naxes_);
}

template class EstimatorBase<KnotPointEstimator>;

}  // namespace cl
