#include "plant/mass_friction_plant.h"

#include <algorithm>
#include <cmath>

#include "plant/root_find.h"

namespace cl {

using plant::signOf;

namespace {
// e^{-40} = 4e-18: below rounding relative to any friction level.
constexpr double kStribeckCut = 40.0;
}  // namespace

const ModelDesc& massFrictionDesc() {
  static const ModelDesc d = [] {
    ModelDesc m;
    m.family = "plant";
    m.type = "mass_friction";
    m.label = "Mass with friction";
    m.doc = "m c'' = u - d - (B c' + f_c sgn(c') + f_s e^{-alpha |c'|} sgn(c')) with c in mm and "
            "forces in N (seed 000 eqs 18-19, Table 1).";
    const double inf = std::numeric_limits<double>::infinity();
    m.params = {
        ParamDesc::real(&MassFrictionPlant::Params::mass, "mass_kg", "Mass", "kg", 0.45, 0.01, 1e4,
                        "m of seed 000 eq 18 (Table 1: 0.45 X, 0.65 Y).")
            .tune(),
        ParamDesc::real(&MassFrictionPlant::Params::viscous, "viscous", "Viscous friction B", "N*s/mm", 0.01, 0, 10,
                        "B of seed 000 eq 19 (Table 1: 0.01)."),
        ParamDesc::real(&MassFrictionPlant::Params::coulomb, "coulomb_n", "Coulomb friction f_c", "N", 3.0, 0, 1e5,
                        "f_c of seed 000 eq 19 (Table 1: 3 X, 4 Y).")
            .tune(),
        ParamDesc::real(&MassFrictionPlant::Params::stat, "static_n", "Static friction f_s", "N", 1.0, 0, 1e5,
                        "f_s of seed 000 eq 19: extra friction at standstill, decaying as "
                        "e^{-alpha |v|} (Table 1: 1 X, 1.5 Y). Breakaway is f_c + f_s."),
        ParamDesc::real(&MassFrictionPlant::Params::stribeck, "stribeck", "Stribeck decay alpha", "s/mm", 2.0, 0, 1000,
                        "alpha of seed 000 eq 19 (Table 1: 2); 0 keeps f_s at every speed."),
        ParamDesc::real(&MassFrictionPlant::Params::saturation, "saturation", "Force saturation", "N", 100.0, 0, inf,
                        "|u| limit of the drive; absent = none.")
            .exclusiveMin()
            .opt(),
    };
    return m;
  }();
  return d;
}

MassFrictionPlant::Params MassFrictionPlant::fromValues(const ParamValues& values) {
  return paramsFrom<Params>(massFrictionDesc(), values);
}

std::unique_ptr<AxisPlant> makeMassFrictionPlant(const ParamValues& values, const PlantContext& ctx) {
  return std::make_unique<MassFrictionPlant>(MassFrictionPlant::fromValues(values), ctx.T);
}

MassFrictionPlant::MassFrictionPlant(const Params& p, double T) : p_(p), k_(1000.0 / p.mass) {
  frictionless_ = p.coulomb == 0 && p.stat == 0;
  constFriction_ = p.coulomb + (p.stribeck == 0 ? p.stat : 0.0);
  // Linear part for the fast path: x' = v, v' = k (w - B v), w = u - d - s f_const.
  Eigen::Matrix2d A;
  A << 0, 1, 0, -k_ * p.viscous;
  const Eigen::Vector2d B(0, k_);
  full_ = plant::Zoh<2, 1>::make(A, B, T);
  // Sub-step: resolve the fastest rate of the friction law (viscous plus the
  // Stribeck slope alpha f_s at v = 0) to lambda h <= 0.1. RK4's error then stays
  // below 1e-7 of the velocity through a breakaway (~1e-10 mm of position), and the
  // viscous mode is far inside RK4's stability region (|lambda h| < 2.78).
  const double rate = k_ * (p.viscous + p.stribeck * p.stat);
  n_ = plant::subStepCount(T, plant::subStepFor(rate, 0.1));
  h_ = T / n_;
  reset(0.0);
}

void MassFrictionPlant::reset(double x0) {
  x_ = x0;
  v_ = 0.0;
  dir_ = 0;
}

double MassFrictionPlant::friction(double v, int s) const {
  double f = p_.viscous * v + s * constFriction_;
  if (p_.stribeck > 0 && p_.stat > 0) f += s * p_.stat * std::exp(-p_.stribeck * s * v);
  return f;
}

bool MassFrictionPlant::stribeckNegligible(double v) const {
  return p_.stribeck == 0 || p_.stat == 0 || p_.stribeck * dir_ * v >= kStribeckCut;
}

namespace {
// e^x for the small exponent steps between RK4 stages: Taylor to x^6 when |x| < 0.05
// (truncation below 2e-13 relative), the library exp otherwise.
inline double expStep(double x) {
  if (std::abs(x) >= 0.05) return std::exp(x);
  constexpr double c2 = 1.0 / 2, c3 = 1.0 / 6, c4 = 1.0 / 24, c5 = 1.0 / 120, c6 = 1.0 / 720;
  return 1 + x * (1 + x * (c2 + x * (c3 + x * (c4 + x * (c5 + x * c6)))));
}
}  // namespace

void MassFrictionPlant::rk4(double& x, double& v, int s, double F, double h) const {
  // The force depends on v only, so the four stages are scalar; x gets the matching
  // RK4 update of x' = v: x + h v + h^2 (k1 + k2 + k3) / 6. The Stribeck factor
  // e^{-alpha s v'} of each stage is e^{-alpha s v} times a short exponential of the
  // stage's velocity change, so a sub-step costs one library exp instead of four.
  const double ks = k_ * s * p_.stat, kc = k_ * (F - s * constFriction_), kb = k_ * p_.viscous;
  const bool stribeck = p_.stribeck > 0 && p_.stat > 0;
  const double as = -p_.stribeck * s;
  const double E = stribeck ? std::exp(as * v) : 0.0;
  auto acc = [&](double dv) {
    const double a = kc - kb * (v + dv);
    return stribeck ? a - ks * E * expStep(as * dv) : a;
  };
  const double k1 = acc(0.0);
  const double k2 = acc(0.5 * h * k1);
  const double k3 = acc(0.5 * h * k2);
  const double k4 = acc(h * k3);
  constexpr double sixth = 1.0 / 6.0;
  x += h * v + h * h * (k1 + k2 + k3) * sixth;
  v += h * (k1 + 2.0 * k2 + 2.0 * k3 + k4) * sixth;
}

void MassFrictionPlant::step(double u, double d) {
  u = std::clamp(u, -p_.saturation, p_.saturation);
  const double F = u - d;
  if (frictionless_) {
    const Eigen::Vector2d z = full_.apply(Eigen::Vector2d(x_, v_), Eigen::Matrix<double, 1, 1>(F));
    x_ = z[0];
    v_ = z[1];
    return;
  }
  if (dir_ == 0) {
    if (std::abs(F) <= breakaway()) return;  // stiction holds for the whole period
    dir_ = signOf(F);
  }
  if (stribeckNegligible(v_)) {
    const Eigen::Vector2d z =
        full_.apply(Eigen::Vector2d(x_, v_), Eigen::Matrix<double, 1, 1>(F - dir_ * constFriction_));
    // v is monotone, so checking both ends covers the whole period.
    if (dir_ * z[1] > 0 && stribeckNegligible(z[1])) {
      x_ = z[0];
      v_ = z[1];
      return;
    }
  }
  subStepped(F);
}

void MassFrictionPlant::subStepped(double F) {
  for (int k = 0; k < n_; ++k) {
    if (dir_ == 0) return;  // stuck: F is constant, so for the rest of the period
    double x1 = x_, v1 = v_;
    rk4(x1, v1, dir_, F, h_);
    if (dir_ * v1 > 0) {
      x_ = x1;
      v_ = v1;
      continue;
    }
    // Zero velocity inside this sub-step: locate it on the RK4 solution.
    const int s = dir_;
    auto f = [&](double t) {
      double xa = x_, va = v_;
      rk4(xa, va, s, F, t);
      return s * va;
    };
    const double tc = plant::findRoot(f, 0.0, h_, s * v_, s * v1, 1e-15 * h_);
    rk4(x_, v_, s, F, tc);
    v_ = 0.0;
    dir_ = std::abs(F) <= breakaway() ? 0 : signOf(F);
    if (dir_ == 0) return;
    // Reversal: F is constant, so the new direction holds for the rest of the period.
    double rest = h_ - tc;
    rk4(x_, v_, dir_, F, rest);
  }
}

}  // namespace cl
