#include "sim/trace_recorder.h"

namespace cl::sim {

void TraceRecorder::begin(Trace& trace, int naxes, std::size_t nModels, std::size_t capacity) {
  tr_ = &trace;
  naxes_ = naxes;
  trace.naxes = naxes;
  auto prepare = [capacity](std::vector<double>& v) {
    v.clear();
    v.reserve(capacity);
  };
  prepare(trace.t);
  prepare(trace.refU);
  prepare(trace.epsReal);
  prepare(trace.epsRealSigned);
  prepare(trace.nearestU);
  prepare(trace.epsControl);
  for (int a = 0; a < 3; ++a) {
    std::vector<double>* arrays[] = {&trace.ref[a], &trace.refVel[a], &trace.refAcc[a], &trace.pos[a],
                                     &trace.meas[a], &trace.err[a],    &trace.u[a]};
    for (auto* v : arrays) {
      if (a < naxes) prepare(*v);
      else v->clear();
    }
  }
  trace.models.resize(nModels);
  counted_.clear();
  counted_.reserve(capacity);
  anyRapid_ = false;
}

TraceView TraceRecorder::view(double T) const {
  const Trace& tr = *tr_;
  TraceView v;
  v.n = tr.size();
  v.naxes = naxes_;
  v.T = T;
  v.t = tr.t.data();
  v.refU = tr.refU.data();
  for (int a = 0; a < naxes_; ++a) {
    v.ref[a] = tr.ref[a].data();
    v.refVel[a] = tr.refVel[a].data();
    v.refAcc[a] = tr.refAcc[a].data();
    v.pos[a] = tr.meas[a].data();
  }
  return v;
}

}  // namespace cl::sim
