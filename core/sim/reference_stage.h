// Stage 1 of a run: the reference. The interpolator's knots, one per sample, then
// the settle samples (the reference stands at the end point with zero velocity and
// acceleration), each marked whether it counts in the metrics (rapid moves of a
// G-code path do not: contour accuracy is a property of feed moves).
//
// The knots are streamed by default (no per-sample storage: a 10^7-sample run
// without a trace needs a few kB here); record() keeps them after the first pass so
// that later passes and later runs on the same reference (an optimiser's thousands
// of runs) read them back instead of interpolating again. Both give the same knots
// bit for bit. A recorded capture supplies its commanded samples as the knots with
// setKnots().
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "geometry/curve.h"
#include "motion/interpolator.h"
#include "sim/scenario.h"

namespace cl::sim {

// The reference of one sample.
struct RefSample {
  const motion::Knot* knot = nullptr;  // point, velocity, acceleration, parameter
  bool settling = false;               // after the last knot: velocity and acceleration are 0
  bool counted = true;                 // counts in the metrics (not on a rapid move)
};

// The interpolator settings a scenario's feed block describes.
motion::InterpolatorSettings interpolatorSettings(const Scenario& s);

class ReferenceStage {
 public:
  ReferenceStage() = default;
  // Plans the reference of `s` on `path` (pieces and speed profile only). Throws
  // InputError ("feed: ...") for settings the interpolator refuses.
  void plan(const Scenario& s, const geo::Curve& path);
  // Uses the given knots (a capture's commanded samples) instead of interpolating.
  void setKnots(std::vector<motion::Knot> knots, const geo::Curve& path, double T, std::size_t settleSamples = 0);
  // Keep the knots of the first pass for the next passes and runs.
  void setRecording(bool on) { recording_ = on; }

  // Before the first pass: knots (an upper bound while streaming) plus settle samples.
  double estimatedSamples() const;
  double duration() const;       // of the reference motion, s
  double pathLength() const { return length_; }
  std::size_t settleSamples() const { return nSettle_; }
  double T() const { return T_; }

  // Starts a pass: the samples come again from the first knot.
  void restart();
  // The reference of the next sample; false when the pass is over.
  bool next(RefSample& out);
  // After a pass: the largest chord error of the knot polygon and the first knot.
  double maxChordError() const { return maxChord_; }
  const motion::Knot& firstKnot() const { return first_; }

 private:
  bool countedAt(double u) const;
  const geo::Curve* path_ = nullptr;
  const std::vector<geo::SegmentInfo>* segments_ = nullptr;  // for the rapid mask, or null
  std::optional<motion::KnotStream> stream_;
  std::vector<motion::Knot> knots_;  // recorded (or given) knots
  bool recording_ = false, haveKnots_ = false;
  double T_ = 1e-3, length_ = 0, maxChord_ = 0;
  std::size_t nSettle_ = 0;
  // The current pass.
  std::size_t k_ = 0, settled_ = 0;
  bool knotsDone_ = false;
  motion::Knot cur_, last_, first_;  // streamed knot, the knot settling holds, the first knot
};

}  // namespace cl::sim
