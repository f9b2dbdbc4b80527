// Pieces shared by the contour controllers (CCC, VG-CCC, CEC): the discrete PID
// they run on the contour error, where their correction enters the axis loops,
// and the parameter descriptions they have in common.
#pragma once

#include <vector>

#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "util/param.h"

namespace cl {

// Discrete PID at the sampling period T, the same discretisation as the axis PID
// (control/pid.h): backward-rectangle integral, backward-difference derivative
// with no kick on the first sample:
//   c_k = kp eps_k + ki T sum_{j<=k} eps_j + kd (eps_k - eps_{k-1}) / T.
class ContourPid {
 public:
  ContourPid() = default;
  ContourPid(double kp, double ki, double kd, double T) : kp_(kp), ki_(ki), kd_(kd), T_(T) {}
  void reset() {
    integral_ = 0.0;
    prev_ = 0.0;
    first_ = true;
  }
  double update(double eps) {
    integral_ += ki_ * T_ * eps;
    const double deriv = first_ ? 0.0 : kd_ * (eps - prev_) / T_;
    first_ = false;
    prev_ = eps;
    return kp_ * eps + integral_ + deriv;
  }
  void setPeriod(double T) { T_ = T; }

 private:
  double kp_ = 1.0, ki_ = 0.0, kd_ = 0.0, T_ = 1e-3;
  double integral_ = 0.0, prev_ = 0.0;
  bool first_ = true;
};

// Where a contour controller's correction enters: added to the axis errors before
// the axis controllers (Error: a position offset in mm, so the gains are
// dimensionless and the axis controller shapes the correction too) or to the axis
// controller outputs (Output: in the plant's input units).
enum class Inject { Error, Output };

// Base of the controllers that compute one correction vector per sample and send
// it to the place `inject` names.
class InjectingController : public ContourController {
 public:
  explicit InjectingController(Inject where) : inject_(where) {}
  ContourCorrection correct(const SampleState& s, const ContourEstimate& e) final {
    Vec3 c = correction(s, e);
    for (int a = s.naxes; a < 3; ++a) c[a] = 0.0;
    ContourCorrection out;
    (inject_ == Inject::Error ? out.error : out.output) = c;
    return out;
  }
  Inject inject() const { return inject_; }

 protected:
  virtual Vec3 correction(const SampleState& s, const ContourEstimate& e) = 0;

 private:
  Inject inject_;
};

namespace contour {

// Parameters of the cross-coupled controllers (CCC, VG-CCC): c = G (kp + ki/s + kd s) eps.
// Filled from a model's description (paramsFrom<CccParams>), which holds the defaults.
struct CccParams {
  double gain = 0, kp = 0, ki = 0, kd = 0;
  Inject inject = Inject::Error;
};

// "inject" with the given default, bound to P::inject.
template <class P>
ParamDesc injectParam(Inject def, const char* why) {
  return ParamDesc::choice(&P::inject, "inject", "Correction enters at",
                           {{"error", Inject::Error}, {"output", Inject::Output}}, def,
                           std::string("error: added to the axis errors before the axis controllers (mm); "
                                       "output: added to the axis controller outputs (plant input units). ") +
                               why);
}
// gain (G), kp, ki, kd of the cross-coupled controllers, bound to CccParams.
std::vector<ParamDesc> cccGainParams(const char* gainDoc);
inline ContourPid pidFrom(const CccParams& p, double T) {
  return ContourPid(p.gain * p.kp, p.gain * p.ki, p.gain * p.kd, T);
}

}  // namespace contour

}  // namespace cl
