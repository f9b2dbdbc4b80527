#include "plant/type1_plant.h"

#include <algorithm>
#include <cmath>

#include "plant/root_find.h"

namespace cl {

using plant::findRoot;
using plant::signOf;

const ModelDesc& type1Desc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "plant";
    m.type = "type1";
    m.label = "Type-1 feed drive";
    m.doc = "Velocity loop tau v' + v = K (u - d - friction), x' = v, driven by the position "
            "controller (seeds 001, 002; SPEC section 9). A P gain kp gives the velocity gain kp K "
            "(seed 001 eq 2). Friction and d are in the drive's input units.";
    const double inf = std::numeric_limits<double>::infinity();
    m.params = {
        ParamDesc::real(&Type1Plant::Params::tau, "time_constant_s", "Velocity-loop time constant", "s", 0.045, 1e-4, 100,
                        "tau of the velocity loop (seed 001 Table 2: 45 ms X, 65 ms Y).")
            .tune(),
        ParamDesc::real(&Type1Plant::Params::gain, "gain_per_s", "Open-loop gain", "1/s", 10.0, 0, 1000,
                        "K: mm/s of velocity per unit input, so kp K is the velocity gain "
                        "(seed 001 Table 2: 10.0 X, 11.5 Y).")
            .exclusiveMin()
            .tune(),
        ParamDesc::real(&Type1Plant::Params::currentLag, "current_lag_s", "Current-loop lag", "s", 0.002, 1e-5, 1,
                        "First-order lag tau_c of the current loop on u before the velocity loop "
                        "(seed 001 section VI); absent = none.")
            .opt(),
        ParamDesc::real(&Type1Plant::Params::saturation, "saturation", "Input saturation", "u", 10.0, 0, inf,
                        "|u| limit of the drive; absent = none.")
            .exclusiveMin()
            .opt(),
        ParamDesc::real(&Type1Plant::Params::coulomb, "coulomb", "Coulomb friction", "u", 0, 0, 1e6,
                        "D_f sgn(v) as an input disturbance (seed 001 eq 5; Table 2: 0.2 X, 0.3 Y).")
            .tune(),
        ParamDesc::real(&Type1Plant::Params::viscous, "viscous", "Viscous friction", "u*s/mm", 0, 0, 1,
                        "Input-side friction per mm/s of velocity (seed 001 section II.2)."),
        ParamDesc::real(&Type1Plant::Params::stat, "static", "Static friction", "u", 0, 0, 1e6,
                        "Extra breakaway force at standstill: the axis sticks while "
                        "|u - d| <= coulomb + static."),
    };
    return m;
  }();
  return d;
}

Type1Plant::Params Type1Plant::fromValues(const ParamValues& values) {
  return paramsFrom<Params>(type1Desc(), values);
}

std::unique_ptr<AxisPlant> makeType1Plant(const ParamValues& values, const PlantContext& ctx) {
  return std::make_unique<Type1Plant>(Type1Plant::fromValues(values), ctx.T);
}

Type1Plant::Type1Plant(const Params& p, double T) : p_(p), T_(T) {
  lag_ = p.currentLag > 0;
  friction_ = p.coulomb > 0 || p.stat > 0;
  breakaway_ = p.coulomb + p.stat;
  const double K = p.gain, tau = p.tau;
  // State z = (x, v, c), input w = (u, d + coulomb sgn v). Viscous friction is linear
  // and stays inside A, so only the sign of the Coulomb term is ever switched.
  A_.setZero();
  B_.setZero();
  A_(0, 1) = 1.0;
  A_(1, 1) = -(1.0 + K * p.viscous) / tau;
  B_(1, 1) = -K / tau;
  if (lag_) {
    A_(1, 2) = K / tau;
    A_(2, 2) = -1.0 / p.currentLag;
    B_(2, 0) = 1.0 / p.currentLag;
  } else {
    B_(1, 0) = K / tau;
  }
  full_ = plant::Zoh<3, 2>::make(A_, B_, T);
  phi2_ = full_.phi.topLeftCorner<2, 2>();
  gamma2_ = full_.gamma.topLeftCorner<2, 2>();
  double rate = -A_(1, 1);
  if (lag_) rate = std::max(rate, 1.0 / p.currentLag);
  n_ = plant::subStepCount(T, plant::subStepFor(rate, 0.5));
  h_ = T / n_;
  sub_ = plant::Zoh<3, 2>::make(A_, B_, h_);
  if (lag_) {
    expLagT_ = std::exp(-T / p.currentLag);
    expLagH_ = std::exp(-h_ / p.currentLag);
  }
  reset(0.0);
}

Type1Plant::Vec Type1Plant::periodStep(const Vec& z, const In& w) const {
  if (lag_) return full_.apply(z, w);
  Vec out;
  out.head<2>() = phi2_ * z.head<2>() + gamma2_ * w;
  out[2] = 0.0;
  return out;
}

void Type1Plant::reset(double x0) {
  z_ = Vec(x0, 0.0, 0.0);
  dir_ = 0;
}

double Type1Plant::steadyInputForVelocity(double v) const {
  return (1.0 + p_.gain * p_.viscous) * v / p_.gain;
}

double Type1Plant::inputForAcceleration(double a) const { return p_.tau * a / p_.gain; }

Type1Plant::Vec Type1Plant::advance(const Vec& z, const In& w, double tau) const {
  // z(tau) = z + tau phi_1(A tau) (A z + B w), phi_1(X) = sum X^k / (k+1)!. A sub-step
  // keeps |A tau| <= 0.5, so the series converges in a dozen terms to rounding.
  Vec term = derivative(z, w) * tau;
  Vec sum = term;
  for (int k = 1; k < 60; ++k) {
    term = (A_ * term) * (tau / (k + 1));
    sum += term;
    if ((term.cwiseAbs().array() <= 1e-17 * sum.cwiseAbs().array()).all()) break;
  }
  return z + sum;
}

bool Type1Plant::fastPathRejects(const Vec& z0, const Vec& z1, const In& w) const {
  // With constant inputs v(t) = a + b e^{-l1 t} + c e^{-l2 t} has at most one extremum,
  // so |v| can only dip to zero inside the period if it ends <= 0 or has an interior
  // minimum (decreasing at the start, increasing at the end).
  const double s = dir_;
  if (s * z1[1] <= 0) return true;
  return s * derivative(z0, w)[1] < 0 && s * derivative(z1, w)[1] > 0;
}

bool Type1Plant::firstZero(const Vec& z0, const Vec& z1, const In& w, double L, double& tc) const {
  const double s = dir_;
  auto f = [&](double t) { return s * advance(z0, w, t)[1]; };
  auto df = [&](double t) { return s * derivative(advance(z0, w, t), w)[1]; };
  const double tol = 1e-15 * L;
  const double f0 = s * z0[1], f1 = s * z1[1];
  const double d0 = s * derivative(z0, w)[1], d1 = s * derivative(z1, w)[1];
  if (f0 < 0) {  // already against the direction (rounding): stop here
    tc = 0.0;
    return true;
  }
  double a = 0.0, b = L, fa = f0, fb = f1;
  if (f1 > 0) {
    if (!(d0 < 0 && d1 > 0) || f0 == 0) return false;
    const double tm = findRoot(df, 0.0, L, d0, d1, tol);
    const double fm = f(tm);
    if (fm > 0) return false;
    b = tm;
    fb = fm;
  } else if (f0 == 0) {
    // Started from rest. A genuine zero lies after the velocity's maximum; without
    // one the velocity only left zero by rounding and the axis stays at rest.
    tc = L;
    if (!(d0 > 0 && d1 < 0)) return true;
    a = findRoot(df, 0.0, L, d0, d1, tol);
    fa = f(a);
    if (fa <= 0) return true;
  }
  tc = findRoot(f, a, b, fa, fb, tol);
  return true;
}

double Type1Plant::breakawayTime(double c0, double u, double d, double L) const {
  // Stuck: x and v frozen, c(t) = u + (c0 - u) e^{-t/tau_c} moves monotonically to u.
  if (std::abs(c0 - d) > breakaway_) return 0.0;
  double level;
  if (u - d > breakaway_) level = d + breakaway_;
  else if (u - d < -breakaway_) level = d - breakaway_;
  else return -1.0;
  const double t = p_.currentLag * std::log((c0 - u) / (level - u));
  return t <= L ? std::max(t, 0.0) : -1.0;
}

void Type1Plant::decideAtRest(double u, double d) {
  const double f = drive(u, d);
  dir_ = std::abs(f) <= breakaway_ ? 0 : signOf(f);
}

void Type1Plant::step(double u, double d) {
  u = std::clamp(u, -p_.saturation, p_.saturation);
  if (!friction_) {
    z_ = periodStep(z_, In(u, d));
    return;
  }
  if (dir_ == 0) {
    if (!lag_) {
      decideAtRest(u, d);  // the drive is constant over the period
      if (dir_ == 0) return;
    } else if (breakawayTime(z_[2], u, d, T_) < 0) {
      z_[2] = u + (z_[2] - u) * expLagT_;
      return;
    }
  }
  if (dir_ != 0) {
    const In w(u, d + p_.coulomb * dir_);
    const Vec z1 = periodStep(z_, w);
    if (!fastPathRejects(z_, z1, w)) {
      z_ = z1;
      return;
    }
  }
  subStepped(u, d);
}

void Type1Plant::subStepped(double u, double d) {
  for (int k = 0; k < n_; ++k) {
    double t = 0.0;
    for (int events = 0; t < h_; ++events) {
      const double L = h_ - t;
      if (events > 16) {
        // Only reachable for pathological parameters: settle the axis at rest.
        z_[1] = 0.0;
        dir_ = 0;
        if (!lag_) return;
        z_[2] = u + (z_[2] - u) * std::exp(-L / p_.currentLag);
        break;
      }
      if (dir_ == 0) {
        if (!lag_) {
          decideAtRest(u, d);
          if (dir_ == 0) return;  // nothing moves for the rest of the period
          continue;
        }
        const double tb = breakawayTime(z_[2], u, d, L);
        if (tb < 0) {
          z_[2] = u + (z_[2] - u) * (t == 0.0 ? expLagH_ : std::exp(-L / p_.currentLag));
          break;
        }
        z_[2] = u + (z_[2] - u) * std::exp(-tb / p_.currentLag);
        t += tb;
        dir_ = signOf(z_[2] - d);
        continue;
      }
      const In w(u, d + p_.coulomb * dir_);
      const Vec z1 = t == 0.0 ? sub_.apply(z_, w) : advance(z_, w, L);
      double tc = 0.0;
      if (!firstZero(z_, z1, w, L, tc)) {
        z_ = z1;
        break;
      }
      z_ = tc == L ? z1 : advance(z_, w, tc);
      z_[1] = 0.0;
      t += tc;
      decideAtRest(u, d);
    }
  }
}

}  // namespace cl
