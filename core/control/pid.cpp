#include "control/pid.h"

#include <algorithm>
#include <cmath>

namespace cl {

namespace {

std::vector<ParamDesc> pidParams(bool withD, bool withI) {
  using G = PidController::Gains;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<ParamDesc> p = {
      ParamDesc::real(&G::kp, "kp", "Proportional gain", "u/mm", 5.0, 0, 1e4,
                      "u = kp e; with a type-1 drive the velocity gain is kp K (seed 001 eq 2; "
                      "Table 2 and seed 000 Table 1 use 5).")
          .log()
          .tune(),
  };
  if (withI) {
    p.push_back(ParamDesc::real(&G::ki, "ki", "Integral gain", "u/(mm*s)", 0.0, 0, 1e6,
                                "Removes steady errors from constant disturbances and friction "
                                "(seed 000 Table 1: 20).")
                    .log()
                    .tune());
  }
  if (withD) {
    p.push_back(ParamDesc::real(&G::kd, "kd", "Derivative gain", "u*s/mm", 0.0, 0, 1e3,
                                "Acts on the error's backward difference (seed 001 Table 2: 0.1; "
                                "seed 000 Table 1: 0.01).")
                    .log()
                    .tune());
    p.push_back(ParamDesc::real(&G::filter, "derivative_filter_s", "Derivative filter", "s", 0.0, 0, 1,
                                "Time constant of the first-order filter on the D term; 0 = none."));
  }
  p.push_back(ParamDesc::real(&G::velocityFf, "velocity_ff", "Velocity feed-forward", "", 0.0, 0, 2,
                              "Weight of the plant's steady input for the reference velocity; "
                              "1 = full.")
                  .tune());
  p.push_back(ParamDesc::real(&G::accelFf, "accel_ff", "Acceleration feed-forward", "", 0.0, 0, 2,
                              "Weight of the plant's input for the reference acceleration; 1 = full.")
                  .tune());
  if (withI) {
    p.push_back(ParamDesc::real(&G::integralLimit, "integral_limit", "Integral limit", "u", 1.0, 0, inf,
                                "|integral term| limit in output units; absent = the plant's "
                                "input limit only.")
                    .exclusiveMin()
                    .opt());
  }
  return p;
}

ModelDesc makeDesc(std::string type, std::string label, std::string doc, bool withD, bool withI) {
  ModelDesc m;
  m.family = "axis_controller";
  m.type = std::move(type);
  m.label = std::move(label);
  m.doc = std::move(doc);
  m.params = pidParams(withD, withI);
  return m;
}

}  // namespace

const ModelDesc& pControllerDesc() {
  static const ModelDesc d = makeDesc("p", "P", "Proportional position control (seed 001 eq 2, "
                                      "seed 002 Table 1).", false, false);
  return d;
}
const ModelDesc& pdControllerDesc() {
  static const ModelDesc d = makeDesc("pd", "PD", "Proportional-derivative position control "
                                      "(seed 001 Table 2).", true, false);
  return d;
}
const ModelDesc& pidControllerDesc() {
  static const ModelDesc d = makeDesc("pid", "PID", "PID position control with anti-windup "
                                      "(seed 000 Table 1).", true, true);
  return d;
}

PidController::Gains PidController::fromValues(const ParamValues& values, const ModelDesc& desc) {
  return paramsFrom<Gains>(desc, values);
}

PidController::PidController(const ModelDesc& desc, const Gains& g, const AxisControllerContext& ctx)
    : type_(desc.type), g_(g), ctx_(ctx) {
  dPole_ = g.filter / (g.filter + ctx.T);
  dGain_ = g.kd / (g.filter + ctx.T);
  iGain_ = g.ki * ctx.T;
}

void PidController::reset() {
  integral_ = 0.0;
  deriv_ = 0.0;
  prevError_ = 0.0;
  first_ = true;
}

double PidController::update(const AxisControlInput& in) {
  const double e = in.error;
  double u = g_.kp * e;
  if (g_.kd != 0.0) {
    if (!first_) deriv_ = dPole_ * deriv_ + dGain_ * (e - prevError_);
    u += deriv_;
  }
  prevError_ = e;
  first_ = false;
  if (g_.velocityFf != 0.0) u += g_.velocityFf * ctx_.ffVelGain * in.refVel;
  if (g_.accelFf != 0.0) u += g_.accelFf * ctx_.ffAccGain * in.refAcc;
  if (g_.ki != 0.0) {
    const double candidate = integral_ + iGain_ * e;
    const double out = u + candidate;
    // Conditional integration: do not wind further into a saturated output.
    const bool windsUp = std::abs(out) > limit_ && (out > 0) == (e > 0) && e != 0.0;
    if (!windsUp) integral_ = candidate;
    const double cap = std::min(limit_, g_.integralLimit);
    integral_ = std::clamp(integral_, -cap, cap);
    u += integral_;
  }
  return u;
}

std::unique_ptr<AxisController> makePController(const ParamValues& v, const AxisControllerContext& ctx) {
  return std::make_unique<PidController>(pControllerDesc(), PidController::fromValues(v, pControllerDesc()), ctx);
}
std::unique_ptr<AxisController> makePdController(const ParamValues& v, const AxisControllerContext& ctx) {
  return std::make_unique<PidController>(pdControllerDesc(), PidController::fromValues(v, pdControllerDesc()), ctx);
}
std::unique_ptr<AxisController> makePidController(const ParamValues& v, const AxisControllerContext& ctx) {
  return std::make_unique<PidController>(pidControllerDesc(), PidController::fromValues(v, pidControllerDesc()), ctx);
}

}  // namespace cl
