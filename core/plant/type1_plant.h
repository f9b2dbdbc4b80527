// Type-1 feed drive (seeds 001, 002; SPEC sections 3 and 9): a velocity loop of time
// constant tau and open-loop gain K driven by the position controller output u,
//   tau_c c' + c = u                      (optional current-loop lag, else c = u)
//   tau v' + v = K (c - d - F(v)),  x' = v
// with friction F(v) = coulomb sgn(v) + viscous v acting as an input disturbance
// (seed 001 eq 5) and a breakaway level coulomb + static at standstill. A P gain kp
// gives the velocity gain kp K (seed 001 eq 2). Units: x mm, v mm/s, u and friction
// in the drive's input units ("u"; K u is mm/s), tau, tau_c s, K 1/s.
//
// Integration: with the friction sign fixed the model is linear with a constant
// input, so every period is advanced by its exact ZOH (matrix exponential, computed
// once per T). Only when the velocity reaches zero inside a period is the period
// split into fixed sub-steps (size from the model's time constants, not from T);
// the zero crossing is located inside its sub-step on the exact solution and the
// axis then sticks (|drive| <= breakaway) or reverses. While stuck nothing moves,
// so the velocity never chatters around zero.
#pragma once

#include <Eigen/Core>

#include <limits>
#include <memory>

#include "plant/axis_plant.h"
#include "plant/zoh.h"

namespace cl {

const ModelDesc& type1Desc();
std::unique_ptr<AxisPlant> makeType1Plant(const ParamValues& values, const PlantContext& ctx);

class Type1Plant final : public AxisPlant {
 public:
  // Build with defaults() or fromValues(): the defaults live in type1Desc() only,
  // whose descriptions are bound to these members (an optional key that is absent
  // keeps the value written here: its "off" value).
  struct Params {
    double tau = 0.0;         // s
    double gain = 0.0;        // K, 1/s
    double currentLag = 0.0;  // tau_c, s; 0 = no current loop
    double saturation = std::numeric_limits<double>::infinity();
    double coulomb = 0.0;  // u
    double viscous = 0.0;  // u per mm/s
    double stat = 0.0;     // u, breakaway above coulomb
  };
  static Params fromValues(const ParamValues& values);
  static Params defaults() { return fromValues({}); }

  Type1Plant(const Params& p, double T);

  std::string_view type() const override { return "type1"; }
  void reset(double x0) override;
  void step(double u, double d) override;
  double position() const override { return z_[0]; }
  double velocity() const override { return z_[1]; }
  double inputLimit() const override { return p_.saturation; }
  // (1 + K viscous) v / K: the velocity loop's DC gain including the viscous term.
  double steadyInputForVelocity(double v) const override;
  double inputForAcceleration(double a) const override;

  const Params& params() const { return p_; }
  bool stuck() const { return friction_ && dir_ == 0; }
  double laggedInput() const { return lag_ ? z_[2] : 0.0; }
  int subStepsPerPeriod() const { return n_; }

 private:
  using Vec = Eigen::Vector3d;  // x, v, c (c unused without the current lag)
  using In = Eigen::Vector2d;   // u, d + friction

  Vec derivative(const Vec& z, const In& w) const { return A_ * z + B_ * w; }
  // One exact period; without the current lag only the (x, v) block is live.
  Vec periodStep(const Vec& z, const In& w) const;
  // Exact solution after tau (<= one sub-step) by the series of phi_1(A tau).
  Vec advance(const Vec& z, const In& w, double tau) const;
  bool fastPathRejects(const Vec& z0, const Vec& z1, const In& w) const;
  // First time in (0, L] where the velocity reaches zero against the current
  // direction of motion; false if it does not.
  bool firstZero(const Vec& z0, const Vec& z1, const In& w, double L, double& tc) const;
  // Stuck with the current lag: time until |c - d| reaches breakaway, or < 0.
  double breakawayTime(double c0, double u, double d, double L) const;
  void subStepped(double u, double d);
  double drive(double u, double d) const { return (lag_ ? z_[2] : u) - d; }
  void decideAtRest(double u, double d);

  Params p_;
  double T_;
  bool lag_ = false;
  bool friction_ = false;
  double breakaway_ = 0.0;
  Eigen::Matrix3d A_;
  Eigen::Matrix<double, 3, 2> B_;
  plant::Zoh<3, 2> full_, sub_;
  Eigen::Matrix2d phi2_;  // (x, v) blocks of full_ for the no-lag case
  Eigen::Matrix2d gamma2_;
  int n_ = 1;
  double h_ = 0.0;
  double expLagT_ = 0.0, expLagH_ = 0.0;  // e^{-T/tau_c}, e^{-h/tau_c}

  Vec z_ = Vec::Zero();
  int dir_ = 0;  // sign of motion; 0 = stuck (only with friction)
};

}  // namespace cl
