#include "sim/run_metrics.h"

#include <algorithm>

namespace cl::sim {

ErrorStats StatsAccumulator::stats() const {
  ErrorStats st;
  if (n_ == 0) return st;
  st.peak = peak_;
  st.mean = sum_ / static_cast<double>(n_);
  st.ise = sq_;
  st.rms = std::sqrt(sq_ / static_cast<double>(n_));
  return st;
}

void MetricsStage::beginPass() {
  samples_ = 0;
  contour_.clear();
  for (int a = 0; a < 3; ++a) {
    tracking_[a].clear();
    effort_[a].clear();
  }
}

void MetricsStage::endPass(int pass, Metrics& m) const {
  PassMetrics pm;
  pm.pass = pass;
  pm.contour = contour_.stats();
  m.iterations.push_back(pm);
}

void MetricsStage::finish(Metrics& m) const {
  m.samples = samples_;
  m.feedSamples = contour_.count();
  m.contour = contour_.stats();
  for (int a = 0; a < naxes_; ++a) {
    m.tracking[a] = tracking_[a].stats();
    const ErrorStats ue = effort_[a].stats();
    m.effortRms[a] = ue.rms;
    m.effortPeak[a] = ue.peak;
  }
}

}  // namespace cl::sim
