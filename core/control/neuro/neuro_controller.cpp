#include "control/neuro/neuro_controller.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <utility>

#include "util/error.h"

namespace cl::neuro {

namespace {

// The folder relative weights files are resolved against: the scenario's, once the
// simulation passes it in the context (a `baseDir` member); the working folder
// until then. Written as a template so that it compiles with and without the member.
template <class Ctx>
std::string baseDirOf(const Ctx& ctx) {
  if constexpr (requires { ctx.baseDir; })
    return std::string(ctx.baseDir);
  else
    return {};
}

std::string resolve(const std::string& file, const std::string& baseDir) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || baseDir.empty()) return file;
  return (std::filesystem::path(baseDir) / p).string();
}

}  // namespace

NeuroController::NeuroController(const NeuroSettings& s) : settings_(s) {}

void NeuroController::setInitialWeights(const NeuroWeights& w, const std::string& where) {
  const SourceLoc loc{where, 0, 0};
  auto mismatch = [&](const std::string& what) { throw InputError(loc, "neuro weights do not fit: " + what); };
  if (w.inputs != settings_.inputs)
    mismatch("trained with input set '" + std::string(inputSetName(w.inputs)) + "', the controller uses '" +
             std::string(inputSetName(settings_.inputs)) + "'");
  if (w.net.hidden() != settings_.hidden)
    mismatch(std::to_string(w.net.hidden()) + " hidden neurons, the controller has " + std::to_string(settings_.hidden));
  if (w.scales.positionMm != settings_.scales.positionMm || w.scales.errorMm != settings_.scales.errorMm)
    mismatch("trained with other input scales (position_scale_mm, error_scale_mm)");
  initial_ = w;
  initialLoaded_ = true;
  if (net_.parameterCount() > 0) startFresh(naxes_);
}

void NeuroController::reset(const ContourControllerContext& ctx, bool keepLearned) {
  if (!initialLoaded_ && !settings_.weightsFile.empty()) {
    const std::string file = resolve(settings_.weightsFile, baseDirOf(ctx));
    setInitialWeights(loadWeights(file), file);
  }
  if (!keepLearned || ctx.naxes != naxes_ || net_.parameterCount() == 0) {
    startFresh(ctx.naxes);
    pass_ = 1;
  } else {
    ++pass_;
  }
  // Per pass: the signal history, the Jacobian sign and the last momentum step start over.
  samples_ = 0;
  hist_ = InputHistory{};
  sign_ = Vec3::Ones();
  prevU_ = prevPrevU_ = Vec3::Zero();
  lastCost_ = 0.0;
  net_.clearMomentum();
}

void NeuroController::startFresh(int naxes) {
  naxes_ = naxes;
  completed_ = 0;
  if (initial_) {
    if (initial_->net.outputs() != naxes)
      throw InputError(SourceLoc{settings_.weightsFile, 0, 0},
                       "neuro weights do not fit: trained for " + std::to_string(initial_->net.outputs()) +
                           " axes, the scenario has " + std::to_string(naxes));
    net_ = initial_->net;
    net_.clearMomentum();
  } else {
    net_.resize(inputCount(settings_.inputs, naxes), settings_.hidden, naxes);
    net_.randomize(settings_.seed, settings_.initRange);
  }
  ring_.resize(static_cast<std::size_t>(settings_.delay) + 1);
  for (auto& a : ring_) net_.prepare(a);
  dEdu_.setZero(naxes);
  grad_.setZero(net_.parameterCount());
}

void NeuroController::unstable(const char* what, double value, double limit, double t) const {
  std::ostringstream m;
  m << "unstable: neuro " << what;
  if (std::isnan(value)) m << " became NaN";
  else m << " exceeded " << limit;
  m << " in pass " << pass_ << " at t = " << t << " s";
  throw UnstableError(m.str());
}

void NeuroController::learnFrom(const SampleState& s, const ContourEstimate& e) {
  // eqs 14-15 (with eq 7's beta): delta_a = -(r_a - c_a) + beta eps deps/dc_a, deps/dc = -K_r.
  const double beta = settings_.beta;
  double cost = 0.0;
  for (int a = 0; a < naxes_; ++a) {
    const double delta = -s.err[a] - beta * e.eps * e.dir[a];
    dEdu_[a] = delta * sign_[a];  // eq 16: dE/du_a = delta_a sign(dc_a/du_a)
    cost += 0.5 * s.err[a] * s.err[a];
  }
  lastCost_ = cost + beta * 0.5 * e.eps * e.eps;
  // The error at t is attributed to the net's output of t - d (d = `jacobian_delay`):
  // back-propagate through that forward pass.
  net_.gradient(slot(samples_ - settings_.delay), dEdu_, grad_);
  net_.learn(grad_, settings_.eta, settings_.momentum);
  const double m = net_.maxAbsParameter();
  if (!(m <= settings_.weightLimit)) unstable("weights", m, settings_.weightLimit, s.t);
}

ContourCorrection NeuroController::correct(const SampleState& s, const ContourEstimate& e) {
  if (samples_ > 0) {
    // The total inputs u(t-1), u(t-2) for the sign estimate (the loop hands in u(t-1)).
    prevPrevU_ = prevU_;
    prevU_ = s.lastInput;
  }
  if (samples_ == 0) {
    hist_.origin = s.ref;
    hist_.prevPos = s.pos;
    hist_.prevErr = s.err;
    hist_.prevNet.setZero();
  } else {
    if (settings_.signMode == SignMode::Estimated && samples_ >= 2) {
      // sign(dc/du) from successive changes: c(t) - c(t-1) against u(t-1) - u(t-2).
      for (int a = 0; a < naxes_; ++a) {
        const double p = (s.pos[a] - hist_.prevPos[a]) * (prevU_[a] - prevPrevU_[a]);
        if (p > 0) sign_[a] = 1.0;
        else if (p < 0) sign_[a] = -1.0;
      }
    }
    if (settings_.eta > 0 && samples_ >= settings_.delay) learnFrom(s, e);
  }
  MlpActivations& cur = slot(samples_);
  fillInputs(settings_.inputs, naxes_, s, e, hist_, settings_.scales, cur.z);
  net_.forward(cur);

  Vec3 out = Vec3::Zero();
  for (int a = 0; a < naxes_; ++a) {
    const double u = cur.u[a];
    if (!(std::fabs(u) <= settings_.outputLimit)) unstable("output", u, settings_.outputLimit, s.t);
    out[a] = u;
  }
  // History for the next sample (eq 20's c(t-1) and u^N(t-1)).
  hist_.prevPos = s.pos;
  hist_.prevErr = s.err;
  hist_.prevNet = out;
  ++samples_;
  ContourCorrection c;
  c.output = out;
  return c;
}

NeuroWeights NeuroController::weights() const {
  NeuroWeights w;
  w.inputs = settings_.inputs;
  w.scales = settings_.scales;
  w.passes = (initial_ ? initial_->passes : 0) + completed_;
  w.net = net_;
  w.net.clearMomentum();
  return w;
}

void NeuroController::endPass(int /*pass*/) {
  completed_ = pass_;
  if (WeightsCapture::active()) WeightsCapture::offer(weights());
}

}  // namespace cl::neuro
