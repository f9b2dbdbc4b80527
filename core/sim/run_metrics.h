// The metrics stage: error statistics accumulated sample by sample (no stored
// arrays), per pass and for the last pass, in the summation order of errorStats()
// so that both give the same numbers bit for bit.
#pragma once

#include <cmath>
#include <cstddef>

#include "sim/simulation.h"

namespace cl::sim {

// Peak, mean, RMS and ISE of a sequence, one value at a time.
class StatsAccumulator {
 public:
  void clear() { *this = StatsAccumulator{}; }
  void add(double e) {
    const double a = std::fabs(e);
    sum_ += a;
    sq_ += e * e;
    if (a > peak_) peak_ = a;
    ++n_;
  }
  std::size_t count() const { return n_; }
  ErrorStats stats() const;

 private:
  double sum_ = 0, sq_ = 0, peak_ = 0;
  std::size_t n_ = 0;
};

// One sample as the metrics see it.
struct MetricSample {
  bool counted = true;          // a feed sample (rapid moves are left out)
  double epsReal = 0;           // exact contour error, >= 0
  const double* err = nullptr;  // tracking error per axis (reference - true position)
  const double* effort = nullptr;  // applied plant input per axis
};

class MetricsStage {
 public:
  explicit MetricsStage(int naxes = 2) : naxes_(naxes) {}
  void beginPass();
  void add(const MetricSample& m) {
    ++samples_;
    if (m.counted) {
      contour_.add(m.epsReal);
      for (int a = 0; a < naxes_; ++a) tracking_[a].add(m.err[a]);
    }
    for (int a = 0; a < naxes_; ++a) effort_[a].add(m.effort[a]);
  }
  // Appends this pass to m.iterations.
  void endPass(int pass, Metrics& m) const;
  // The run's figures from the last pass (contour, tracking, effort, sample counts).
  void finish(Metrics& m) const;

 private:
  int naxes_;
  std::size_t samples_ = 0;
  StatsAccumulator contour_, tracking_[3], effort_[3];
};

}  // namespace cl::sim
