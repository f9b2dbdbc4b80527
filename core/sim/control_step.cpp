#include "sim/control_step.h"

#include "util/error.h"

namespace cl::sim {

ControlStep::ControlStep(const Scenario& s, const geo::Curve& path)
    : T_(s.T()), naxes_(s.naxes()), dist_(s, s.T()) {
  if (naxes_ < 2 || naxes_ > 3) throw InputError({}, "axes: need x and y (and optionally z)");
  axes_.reserve(static_cast<std::size_t>(naxes_));
  for (int a = 0; a < naxes_; ++a) axes_.emplace_back(s.axes[static_cast<std::size_t>(a)], T_);
  cc_ = makeContourController(s.contourController);
  hasCC_ = s.contourController.type != "none";
  if (s.estimator != "none") est_ = makeEstimator(ModelConfig{s.estimator, s.estimatorParams});
  runEstimator_ = est_ && (!hasCC_ || cc_->needsEstimate());
  ectx_.curve = &path;
  ectx_.T = T_;
  ectx_.naxes = naxes_;
  // No estimator reads the whole knot list; the reference is streamed (sim/reference_stage.h).
  ectx_.knots = nullptr;
  ectx_.knotU = nullptr;
  cctx_ = ContourControllerContext{T_, naxes_, &path, s.baseDir};
}

void ControlStep::reset(const Vec3& start, int pass) {
  for (int a = 0; a < naxes_; ++a) axes_[static_cast<std::size_t>(a)].reset(start[a]);
  if (est_) est_->reset(ectx_);
  cc_->reset(cctx_, pass > 1);
  dist_.reset();
  prevMeas_ = Vec3::Zero();
  lastInput_ = Vec3::Zero();
}

StepResult ControlStep::step(std::size_t k, const motion::Knot& ref, bool settling) {
  StepResult r;
  SampleState& st = r.state;
  st.k = static_cast<int>(k);
  st.t = static_cast<double>(k) * T_;
  st.naxes = naxes_;
  st.ref = ref.p;
  st.refVel = settling ? Vec3::Zero() : ref.vel;
  st.refAcc = settling ? Vec3::Zero() : ref.acc;
  st.refU = ref.u;
  for (int a = 0; a < naxes_; ++a) {
    const AxisRuntime& ax = axes_[static_cast<std::size_t>(a)];
    r.truePos[a] = ax.position();
    st.pos[a] = ax.measured();
  }
  st.vel = k > 0 ? Vec3((st.pos - prevMeas_) / T_) : Vec3::Zero();
  st.err = st.ref - st.pos;
  st.lastInput = lastInput_;
  prevMeas_ = st.pos;

  ContourEstimate ce;
  if (runEstimator_) ce = est_->update(st);
  ContourCorrection corr;
  if (hasCC_) corr = cc_->correct(st, ce);
  Vec3 u = Vec3::Zero();
  for (int a = 0; a < naxes_; ++a)
    u[a] = axes_[static_cast<std::size_t>(a)].control(
        AxisControlInput{st.err[a] + corr.error[a], st.refVel[a], st.refAcc[a]});
  if (hasCC_) u += corr.output;
  lastInput_ = u;
  r.epsControl = ce.eps;

  const Vec3 d = dist_.force(st);
  for (int a = 0; a < naxes_; ++a) r.applied[a] = axes_[static_cast<std::size_t>(a)].step(u[a], d[a]);
  return r;
}

}  // namespace cl::sim
