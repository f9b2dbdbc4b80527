// Per-axis position controller: P, PD and PID are one implementation (SPEC section
// 5; its output is seed 000's u^H of eqs 3-4). The three types differ only in the
// keys they accept: "p" {kp, feed-forward}, "pd" adds {kd, derivative_filter_s},
// "pid" adds {ki, integral_limit}, so a scenario cannot set a gain its type ignores.
//
// Discrete time at the sampling period T, with e_k = reference - measured:
//   P_k = kp e_k
//   I_k = I_{k-1} + ki T e_k                       (backward rectangle)
//   D_k = (T_f D_{k-1} + kd (e_k - e_{k-1})) / (T_f + T)
//         (backward difference of the error through kd s / (T_f s + 1), backward Euler;
//          T_f = 0 gives kd (e_k - e_{k-1}) / T; D_0 = 0, no kick on the first sample)
//   F_k = velocity_ff * ffVelGain * refVel + accel_ff * ffAccGain * refAcc
//   u_k = P_k + I_k + D_k + F_k
// Anti-windup against the plant limit L (setOutputLimit): the integral is frozen
// while the output is beyond L and the error would drive it further (conditional
// integration), and |I| never exceeds min(L, integral_limit). With ki = kd = 0 and
// no feed-forward the output is exactly kp e_k.
#pragma once

#include <limits>
#include <memory>

#include "control/axis_controller.h"

namespace cl {

const ModelDesc& pControllerDesc();
const ModelDesc& pdControllerDesc();
const ModelDesc& pidControllerDesc();

class PidController final : public AxisController {
 public:
  // Bound to the descriptions below (the defaults live there; an optional key that
  // is absent keeps the value written here: its "off" value).
  struct Gains {
    double kp = 0.0, ki = 0.0, kd = 0.0;
    double filter = 0.0;  // derivative_filter_s, s
    double velocityFf = 0.0, accelFf = 0.0;
    double integralLimit = std::numeric_limits<double>::infinity();
  };
  // Reads the keys `desc` declares (defaults from desc; undeclared gains stay 0).
  static Gains fromValues(const ParamValues& values, const ModelDesc& desc);

  PidController(const ModelDesc& desc, const Gains& g, const AxisControllerContext& ctx);

  std::string_view type() const override { return type_; }
  void reset() override;
  double update(const AxisControlInput& in) override;
  void setOutputLimit(double limit) override { limit_ = limit; }

  const Gains& gains() const { return g_; }
  double integralTerm() const { return integral_; }
  double derivativeTerm() const { return deriv_; }

 private:
  std::string_view type_;
  Gains g_;
  AxisControllerContext ctx_;
  double limit_ = std::numeric_limits<double>::infinity();
  // Discrete coefficients: D_k = dPole_ D_{k-1} + dGain_ (e_k - e_{k-1}), I += iGain_ e.
  double dPole_ = 0.0, dGain_ = 0.0, iGain_ = 0.0;
  double integral_ = 0.0, deriv_ = 0.0, prevError_ = 0.0;
  bool first_ = true;
};

std::unique_ptr<AxisController> makePController(const ParamValues& v, const AxisControllerContext& ctx);
std::unique_ptr<AxisController> makePdController(const ParamValues& v, const AxisControllerContext& ctx);
std::unique_ptr<AxisController> makePidController(const ParamValues& v, const AxisControllerContext& ctx);

}  // namespace cl
