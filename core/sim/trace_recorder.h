// The trace-recording stage: one row per sample of a pass into a Trace (structure
// of arrays). Rows are appended into reserved capacity, so no array is zero-filled
// first and no page is touched before its row is written; a recorder reused for
// the next pass or run keeps its capacity (no reallocation).
#pragma once

#include <cstddef>
#include <vector>

#include "estimate/contour_estimator.h"
#include "sim/simulation.h"

namespace cl::sim {

// One row: the reference, the true and measured positions, errors, inputs and the
// exact and in-loop contour errors.
struct TraceRow {
  double t = 0, refU = 0;
  const SampleState* state = nullptr;  // ref, refVel, refAcc (zero while settling), measured pos
  const double* truePos = nullptr;
  const double* applied = nullptr;
  double epsReal = 0, epsRealSigned = 0, nearestU = 0, epsControl = 0;
  bool counted = true;
};

// Takes the rows of the last pass as they are produced (a trace.csv written while
// the run goes, with no trace arrays in memory).
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void row(const TraceRow& r) = 0;
};

class TraceRecorder {
 public:
  // Starts a pass of about `capacity` rows into `trace` (its arrays keep their capacity).
  void begin(Trace& trace, int naxes, std::size_t nModels, std::size_t capacity);
  void add(const TraceRow& r) {
    Trace& tr = *tr_;
    tr.t.push_back(r.t);
    tr.refU.push_back(r.refU);
    tr.epsReal.push_back(r.epsReal);
    tr.epsRealSigned.push_back(r.epsRealSigned);
    tr.nearestU.push_back(r.nearestU);
    tr.epsControl.push_back(r.epsControl);
    const SampleState& st = *r.state;
    for (int a = 0; a < naxes_; ++a) {
      tr.ref[a].push_back(st.ref[a]);
      tr.refVel[a].push_back(st.refVel[a]);
      tr.refAcc[a].push_back(st.refAcc[a]);
      tr.pos[a].push_back(r.truePos[a]);
      tr.meas[a].push_back(st.pos[a]);
      tr.err[a].push_back(st.ref[a] - r.truePos[a]);
      tr.u[a].push_back(r.applied[a]);
    }
    counted_.push_back(r.counted ? 1 : 0);
    anyRapid_ = anyRapid_ || !r.counted;
  }
  // The recorded rows as the batch estimators read them (measured positions).
  TraceView view(double T) const;
  // Per row: 1 when it counts in the metrics; null when every row counts.
  const std::vector<char>* counted() const { return anyRapid_ ? &counted_ : nullptr; }

 private:
  Trace* tr_ = nullptr;
  int naxes_ = 2;
  std::vector<char> counted_;
  bool anyRapid_ = false;
};

}  // namespace cl::sim
