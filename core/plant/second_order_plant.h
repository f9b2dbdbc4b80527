// Generic second-order drive: a motor of inertia J and viscous damping B with torque
// constant Kt, driving the table through a lead screw of pitch p:
//   J theta'' = Kt (u - d) - B theta',   x = theta p / (2 pi)
// Units: theta rad, J kg*m^2 (all inertia reflected to the motor), B N*m*s/rad,
// Kt N*m per input unit, p mm/rev, x mm. The disturbance d is in input units like
// every plant's (a table force F in N is d = F p / (2 pi 1000 Kt)). In table units
//   x'' = (p Kt / (2 pi J)) (u - d) - (B / J) x'
// which is linear, so every period is one exact ZOH step.
#pragma once

#include <Eigen/Core>

#include <limits>
#include <memory>

#include "plant/axis_plant.h"
#include "plant/zoh.h"

namespace cl {

const ModelDesc& secondOrderDesc();
std::unique_ptr<AxisPlant> makeSecondOrderPlant(const ParamValues& values, const PlantContext& ctx);

class SecondOrderPlant final : public AxisPlant {
 public:
  // Build with defaults() or fromValues(): the defaults live in secondOrderDesc() only,
  // whose descriptions are bound to these members (an optional key that is absent
  // keeps the value written here: its "off" value).
  struct Params {
    double inertia = 1.0;         // J, kg*m^2
    double damping = 0.0;         // B, N*m*s/rad
    double torqueConstant = 1.0;  // Kt, N*m/u
    double pitch = 1.0;           // mm/rev
    double saturation = std::numeric_limits<double>::infinity();
  };
  static Params fromValues(const ParamValues& values);
  static Params defaults() { return fromValues({}); }

  SecondOrderPlant(const Params& p, double T);

  std::string_view type() const override { return "second_order"; }
  void reset(double x0) override { z_ = Eigen::Vector2d(x0, 0.0); }
  void step(double u, double d) override;
  double position() const override { return z_[0]; }
  double velocity() const override { return z_[1]; }
  double inputLimit() const override { return p_.saturation; }
  // B v / Kt in consistent units: (B / J) v / (p Kt / (2 pi J)).
  double steadyInputForVelocity(double v) const override { return beta_ * v / gain_; }
  double inputForAcceleration(double a) const override { return a / gain_; }

  double accelPerInput() const { return gain_; }  // mm/s^2 per input unit
  double dampingRate() const { return beta_; }    // B / J, 1/s

 private:
  Params p_;
  double gain_, beta_;
  plant::Zoh<2, 1> full_;
  Eigen::Vector2d z_ = Eigen::Vector2d::Zero();
};

}  // namespace cl
