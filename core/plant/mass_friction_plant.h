// Mass with friction (seed 000 eqs 18-19):
//   m c'' = u - d - F(c'),  F(v) = B v + f_c sgn(v) + f_s e^{-alpha |v|} sgn(v)
// Units: c in mm, u, d and forces in N, m in kg, B in N*s/mm, alpha in s/mm, so the
// acceleration is 1000 (u - d - F) / m mm/s^2 (1 N / 1 kg = 1000 mm/s^2).
//
// Integration: at standstill the axis sticks while |u - d| <= f_c + f_s (the
// friction at v = 0+); u and d are held over the period, so that test is exact.
// Moving, v obeys an autonomous 1-D ODE, hence is monotone over a period and its
// zero can only be at a sub-step end: fixed RK4 sub-steps (size from the model's
// rates, not from T) detect it and it is located inside the sub-step by root finding
// on the RK4 solution; the axis then sticks or reverses. Once the Stribeck term is
// below rounding (alpha |v| >= 40) the model is linear, and a period is advanced by
// its exact ZOH instead (a few ns).
#pragma once

#include <Eigen/Core>

#include <limits>
#include <memory>

#include "plant/axis_plant.h"
#include "plant/zoh.h"

namespace cl {

const ModelDesc& massFrictionDesc();
std::unique_ptr<AxisPlant> makeMassFrictionPlant(const ParamValues& values, const PlantContext& ctx);

class MassFrictionPlant final : public AxisPlant {
 public:
  // Build with defaults() or fromValues(): the defaults live in massFrictionDesc() only,
  // whose descriptions are bound to these members (an optional key that is absent
  // keeps the value written here: its "off" value).
  struct Params {
    double mass = 1.0;      // kg
    double viscous = 0.0;   // B, N*s/mm
    double coulomb = 0.0;   // f_c, N
    double stat = 0.0;      // f_s, N
    double stribeck = 0.0;  // alpha, s/mm
    double saturation = std::numeric_limits<double>::infinity();
  };
  static Params fromValues(const ParamValues& values);
  static Params defaults() { return fromValues({}); }

  MassFrictionPlant(const Params& p, double T);

  std::string_view type() const override { return "mass_friction"; }
  void reset(double x0) override;
  void step(double u, double d) override;
  double position() const override { return x_; }
  double velocity() const override { return v_; }
  double inputLimit() const override { return p_.saturation; }
  // B v: the viscous force at velocity v (Coulomb and Stribeck ignored).
  double steadyInputForVelocity(double v) const override { return p_.viscous * v; }
  // m a / 1000 (N for a in mm/s^2).
  double inputForAcceleration(double a) const override { return p_.mass * a / 1000.0; }

  const Params& params() const { return p_; }
  bool stuck() const { return dir_ == 0; }
  double breakaway() const { return p_.coulomb + p_.stat; }
  // Friction force of seed 000 eq 19 while moving in direction s at velocity v.
  double friction(double v, int s) const;
  int subStepsPerPeriod() const { return n_; }

 private:
  double accel(double v, int s, double F) const { return k_ * (F - friction(v, s)); }
  void rk4(double& x, double& v, int s, double F, double h) const;
  bool stribeckNegligible(double v) const;
  void subStepped(double F);

  Params p_;
  double k_;  // 1000 / m
  bool frictionless_;
  double constFriction_;  // f_c, plus f_s when alpha = 0 (no decay)
  plant::Zoh<2, 1> full_;
  int n_ = 1;
  double h_ = 0.0;

  double x_ = 0.0, v_ = 0.0;
  int dir_ = 0;  // sign of motion, 0 = stuck
};

}  // namespace cl
