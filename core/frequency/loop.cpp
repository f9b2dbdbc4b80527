#include "frequency/loop.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "control/pid.h"
#include "plant/imperfections.h"
#include "plant/mass_friction_plant.h"
#include "plant/root_find.h"
#include "plant/second_order_plant.h"
#include "plant/type1_plant.h"
#include "plant/zoh.h"
#include "util/error.h"

namespace cl::freq {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

void addNote(std::string& notes, const std::string& n) {
  if (!notes.empty()) notes += "; ";
  notes += n;
}

[[noreturn]] void noLinearModel(const JsonNode* axes, const std::string& axis, const std::string& msg) {
  if (axes && axes->has(axis)) {
    const JsonNode ax = axes->at(axis);
    if (ax.has("plant")) ax.at("plant").fail("axis " + axis + " plant: " + msg);
    ax.fail("axis " + axis + ": " + msg);
  }
  throw InputError({}, "axes." + axis + ".plant: " + msg);
}

const ModelDesc* controllerDesc(const std::string& type) {
  for (const auto& e : axisControllerTable())
    if (e.desc->type == type) return e.desc;
  return nullptr;
}

}  // namespace

double LoopModel::nyquistRad() const { return kPi / T; }

void LoopModel::prepare() {
  // Faddeev-LeVerrier: det(zI - phi) = sum_k d_k z^{n-k} (d_0 = 1) and
  // adj(zI - phi) = sum_{k=1..n} M_k z^{n-k}, M_1 = I, M_k = phi M_{k-1} + d_{k-1} I,
  // d_k = -tr(phi M_k) / k.
  const Eigen::Index n = phi.rows();
  den = Eigen::VectorXd::Zero(n + 1);
  num = Eigen::VectorXd::Zero(n + 1);
  den(0) = 1.0;
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index k = 1; k <= n; ++k) {
    if (k > 1) M = phi * M + den(k - 1) * Eigen::MatrixXd::Identity(n, n);
    den(k) = -(phi * M).trace() / static_cast<double>(k);
    num(k) = (c * M * gamma.col(0))(0);  // coefficient of z^{n-k}
  }
}

cplx LoopModel::plant(double w) const {
  const cplx z = std::polar(1.0, w * T);
  if (den.size() > 0) {
    cplx a = num(0), b = den(0);
    for (Eigen::Index k = 1; k < den.size(); ++k) {
      a = a * z + num(k);
      b = b * z + den(k);
    }
    return a / b;
  }
  Eigen::MatrixXcd M = -phi.cast<cplx>();
  M.diagonal().array() += z;
  const Eigen::VectorXcd x = M.partialPivLu().solve(gamma.col(0).cast<cplx>());
  return (c.cast<cplx>() * x)(0);
}

cplx LoopModel::controller(double w) const {
  const cplx z = std::polar(1.0, w * T);
  cplx C = kp;
  if (ki != 0.0) C += ki * T * z / (z - 1.0);  // I_k = I_{k-1} + ki T e_k
  if (kd != 0.0) {
    const double a = filter / (filter + T), g = kd / (filter + T);
    C += g * (z - 1.0) / (z - a);  // D_k = a D_{k-1} + g (e_k - e_{k-1})
  }
  return C;
}

cplx LoopModel::closed(double w) const {
  const cplx L = open(w);
  return L / (1.0 + L);
}

cplx LoopModel::sensitivity(double w) const { return 1.0 / (1.0 + open(w)); }

cplx LoopModel::followingError(double w) const {
  // A sinusoidal reference r = e^{jwt} has r' = jw r and r'' = -w^2 r exactly, which is
  // what the interpolator hands the feed-forward.
  const cplx s(0.0, w);
  const cplx F = ffVel * s + ffAcc * s * s;
  return sensitivity(w) * (1.0 - F * plant(w));
}

Eigen::VectorXcd LoopModel::closedLoopPoles() const {
  // State: plant x (n), then I_{k-1} (if ki), D_{k-1} and e_{k-1} (if kd). With r = 0,
  // e_k = -c x_k and u_k = (kp + ki T + g) e_k + I_{k-1} + a D_{k-1} - g e_{k-1}.
  const Eigen::Index n = phi.rows();
  const bool hasI = ki != 0.0, hasD = kd != 0.0;
  const Eigen::Index N = n + (hasI ? 1 : 0) + (hasD ? 2 : 0);
  const double a = filter / (filter + T), g = hasD ? kd / (filter + T) : 0.0;
  const double ke = kp + (hasI ? ki * T : 0.0) + g;
  // u_k = U x_k + V s_k (s = controller states).
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(N, N);
  Eigen::RowVectorXd U = -ke * c;
  Eigen::RowVectorXd V = Eigen::RowVectorXd::Zero(N - n);
  Eigen::Index iI = -1, iD = -1, iE = -1, k = 0;
  if (hasI) iI = k++;
  if (hasD) {
    iD = k++;
    iE = k++;
  }
  if (hasI) V(iI) = 1.0;
  if (hasD) {
    V(iD) = a;
    V(iE) = -g;
  }
  M.topLeftCorner(n, n) = phi + gamma.col(0) * U;
  M.topRightCorner(n, N - n) = gamma.col(0) * V;
  if (hasI) {
    // I_k = I_{k-1} + ki T e_k
    M.block(n + iI, 0, 1, n) = -ki * T * c;
    M(n + iI, n + iI) = 1.0;
  }
  if (hasD) {
    // D_k = a D_{k-1} + g e_k - g e_{k-1};  e_k = -c x_k
    M.block(n + iD, 0, 1, n) = -g * c;
    M(n + iD, n + iD) = a;
    M(n + iD, n + iE) = -g;
    M.block(n + iE, 0, 1, n) = -c;
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  return es.eigenvalues();
}

LoopModel loopModel(const Scenario& s, int index, const JsonNode* axes) {
  const AxisSpec& spec = s.axes.at(static_cast<std::size_t>(index));
  LoopModel m;
  m.axis = spec.name;
  m.plantType = spec.plant.type;
  m.T = s.T();
  const std::string& pt = spec.plant.type;
  Eigen::MatrixXd A, B;
  double ffVelGain = 0, ffAccGain = 0;
  if (pt == "type1") {
    const auto p = Type1Plant::fromValues(spec.plant.values);
    const bool lag = p.currentLag > 0;
    const int n = lag ? 3 : 2;
    A = Eigen::MatrixXd::Zero(n, n);
    B = Eigen::MatrixXd::Zero(n, 1);
    // tau v' + v = K (c - viscous v), x' = v, tau_c c' + c = u (type1_plant.h).
    A(0, 1) = 1.0;
    A(1, 1) = -(1.0 + p.gain * p.viscous) / p.tau;
    if (lag) {
      A(1, 2) = p.gain / p.tau;
      A(2, 2) = -1.0 / p.currentLag;
      B(2, 0) = 1.0 / p.currentLag;
    } else {
      B(1, 0) = p.gain / p.tau;
    }
    if (p.coulomb > 0 || p.stat > 0) addNote(m.notes, "Coulomb/static friction ignored");
    if (std::isfinite(p.saturation)) addNote(m.notes, "saturation ignored");
    m.breakaway = std::max(p.coulomb, p.stat);
    m.saturation = p.saturation;
    m.plantVelocityGain = p.gain / (1.0 + p.gain * p.viscous);
    ffVelGain = (1.0 + p.gain * p.viscous) / p.gain;
    ffAccGain = p.tau / p.gain;
  } else if (pt == "mass_friction") {
    const auto p = MassFrictionPlant::fromValues(spec.plant.values);
    if (p.viscous == 0.0 && (p.coulomb > 0 || p.stat > 0))
      noLinearModel(axes, spec.name,
                    "mass_friction with viscous = 0 has no linear model: its friction is Coulomb/static "
                    "only, with no viscous part to linearise about (set viscous > 0 to analyse it)");
    // m x'' = u - B x' (N, kg, mm: 1000 mm/s^2 per N/kg), friction linearised about B.
    const double k = 1000.0 / p.mass;
    A = Eigen::MatrixXd::Zero(2, 2);
    B = Eigen::MatrixXd::Zero(2, 1);
    A(0, 1) = 1.0;
    A(1, 1) = -k * p.viscous;
    B(1, 0) = k;
    if (p.coulomb > 0 || p.stat > 0) addNote(m.notes, "friction linearised about its viscous part (Coulomb, static, Stribeck ignored)");
    if (std::isfinite(p.saturation)) addNote(m.notes, "saturation ignored");
    m.breakaway = std::max(p.coulomb, p.stat);
    m.saturation = p.saturation;
    m.plantVelocityGain = p.viscous > 0 ? 1.0 / p.viscous : kInf;
    ffVelGain = p.viscous;
    ffAccGain = p.mass / 1000.0;
  } else if (pt == "second_order") {
    const auto p = SecondOrderPlant::fromValues(spec.plant.values);
    const double gain = p.pitch * p.torqueConstant / (2.0 * kPi * p.inertia);
    const double beta = p.damping / p.inertia;
    A = Eigen::MatrixXd::Zero(2, 2);
    B = Eigen::MatrixXd::Zero(2, 1);
    A(0, 1) = 1.0;
    A(1, 1) = -beta;
    B(1, 0) = gain;
    if (std::isfinite(p.saturation)) addNote(m.notes, "saturation ignored");
    m.saturation = p.saturation;
    m.plantVelocityGain = beta > 0 ? gain / beta : kInf;
    ffVelGain = beta / gain;
    ffAccGain = 1.0 / gain;
  } else {
    noLinearModel(axes, spec.name, "plant type '" + pt + "' has no linear model for the frequency analysis");
  }
  m.A = A;
  m.B = B;
  const plant::ZohDynamic d = plant::zohDiscretise(A, B, m.T);
  m.phi = d.phi;
  m.gamma = d.gamma;
  m.c = Eigen::RowVectorXd::Zero(A.rows());
  m.c(0) = 1.0;
  m.prepare();

  const ModelDesc* cd = controllerDesc(spec.controller.type);
  if (!cd) {
    if (axes && axes->has(spec.name) && axes->at(spec.name).has("controller"))
      axes->at(spec.name).at("controller").fail("controller type '" + spec.controller.type +
                                                "' has no linear model for the frequency analysis");
    throw InputError({}, "axes." + spec.name + ".controller: type '" + spec.controller.type +
                             "' has no linear model for the frequency analysis");
  }
  const auto g = PidController::fromValues(spec.controller.values, *cd);
  m.kp = g.kp;
  m.ki = g.ki;
  m.kd = g.kd;
  m.filter = g.filter;
  m.integral = g.ki != 0.0;
  m.velocityFf = g.velocityFf;
  m.ffVel = g.velocityFf * ffVelGain;
  m.ffAcc = g.accelFf * ffAccGain;
  if (m.integral) addNote(m.notes, "anti-windup ignored");

  const ImperfectionParams ip = imperfectionParams(spec.imperfections);
  if (ip.backlash > 0) addNote(m.notes, "backlash ignored");
  if (ip.resolution > 0) addNote(m.notes, "encoder quantisation ignored");
  if (ip.noise > 0) addNote(m.notes, "measurement noise ignored");
  if (s.contourController.type != "none")
    addNote(m.notes, "contour controller '" + s.contourController.type + "' ignored (per-axis loops)");
  return m;
}

std::vector<double> logGridHz(double fMinHz, double nyquistHz, int points) {
  std::vector<double> f(static_cast<std::size_t>(std::max(points, 2)));
  const double l0 = std::log(fMinHz), l1 = std::log(nyquistHz);
  const std::size_t n = f.size();
  for (std::size_t i = 0; i < n; ++i)
    f[i] = std::exp(l0 + (l1 - l0) * static_cast<double>(i) / static_cast<double>(n - 1));
  f.back() = nyquistHz;
  return f;
}

namespace {

// The bracketing grid (rad/s): log spaced up to the Nyquist frequency. Only its sign
// changes are used; every root is refined on the exact response.
std::vector<double> bracketGrid(const LoopModel& m) {
  const double wn = m.nyquistRad();
  constexpr int kPoints = 1200;
  std::vector<double> w(kPoints);
  const double l0 = std::log(wn * 1e-7), l1 = std::log(wn);
  for (int i = 0; i < kPoints; ++i) w[static_cast<std::size_t>(i)] = std::exp(l0 + (l1 - l0) * i / (kPoints - 1));
  w.back() = wn;
  return w;
}

template <class F>
double refine(F&& f, double a, double b, double fa, double fb) {
  return plant::findRoot(f, a, b, fa, fb, 1e-15 * b);
}

double wrapDeg(double d) {
  while (d > 180.0) d -= 360.0;
  while (d <= -180.0) d += 360.0;
  return d;
}

// Largest of f on [a, b] by golden-section search (f unimodal near a grid peak).
template <class F>
double goldenMax(F&& f, double a, double b) {
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(c), fd = f(d);
  for (int i = 0; i < 80 && b - a > 1e-13 * b; ++i) {
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - r * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + r * (b - a);
      fd = f(d);
    }
  }
  return std::max(fc, fd);
}

// The peak of f over the grid (fg(i) = f(w[i]) without recomputing), refined locally.
template <class F, class G>
double peakOver(const std::vector<double>& w, F&& f, G&& fg) {
  std::size_t best = 0;
  double fb = -kInf;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double v = fg(i);
    if (v > fb) {
      fb = v;
      best = i;
    }
  }
  const double a = w[best > 0 ? best - 1 : 0], b = w[std::min(best + 1, w.size() - 1)];
  return std::max(fb, goldenMax(f, a, b));
}

}  // namespace

AxisAnalysis analyseAxis(const LoopModel& m, double feed) {
  AxisAnalysis r;
  AxisMargins& g = r.m;
  g.notes = m.notes;
  const Eigen::VectorXcd poles = m.closedLoopPoles();
  r.max_pole_radius = poles.size() ? poles.cwiseAbs().maxCoeff() : 0.0;
  g.stable = r.max_pole_radius < 1.0;

  const std::vector<double> w = bracketGrid(m);
  const double wn = m.nyquistRad();
  const double toHz = 1.0 / (2.0 * kPi);

  // L on the bracketing grid once; every sign change is then refined on the exact L.
  std::vector<cplx> Lg(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) Lg[i] = m.open(w[i]);

  // Gain crossovers: log|L| = 0. The phase margin is the smallest over them.
  auto logMag = [&](double x) { return std::log(std::abs(m.open(x))); };
  double pm = kInf, wc = 0.0;
  {
    double fa = std::log(std::abs(Lg[0]));
    for (std::size_t i = 1; i < w.size(); ++i) {
      const double fb = std::log(std::abs(Lg[i]));
      if ((fa > 0) != (fb > 0) || fb == 0.0) {
        const double x = refine(logMag, w[i - 1], w[i], fa, fb);
        const double p = wrapDeg(180.0 + std::arg(m.open(x)) * 180.0 / kPi);
        if (p < pm) {
          pm = p;
          wc = x;
        }
      }
      fa = fb;
    }
  }
  g.phase_margin_deg = pm;
  g.crossover_hz = wc * toHz;

  // Phase crossovers: sin(arg L) = Im L / |L| changes sign with Re L < 0; the
  // Nyquist frequency counts too when L(-1) is negative real.
  auto sinArg = [&](double x) {
    const cplx L = m.open(x);
    return L.imag() / std::abs(L);
  };
  // A stable loop's gain margin is read at the phase crossovers where |L| < 1 (how far
  // the gain may rise), the smallest; a PID's low-frequency crossing with |L| > 1 is
  // a lower margin and not reported.
  double gm = kInf, wp = 0.0, gmLow = -kInf, wpLow = 0.0;
  auto phaseCrossing = [&](double x) {
    const cplx L = m.open(x);
    if (L.real() >= 0) return;
    const double db = -20.0 * std::log10(std::abs(L));
    if (db >= 0 && db < gm) {
      gm = db;
      wp = x;
    } else if (db < 0 && db > gmLow) {
      gmLow = db;
      wpLow = x;
    }
  };
  {
    // Interior crossings (the Nyquist point itself, where L is real, is taken apart).
    auto sinArgG = [&](std::size_t i) { return Lg[i].imag() / std::abs(Lg[i]); };
    double fa = sinArgG(0);
    for (std::size_t i = 1; i + 1 < w.size(); ++i) {
      const double fb = sinArgG(i);
      if ((fa > 0) != (fb > 0) || fb == 0.0) phaseCrossing(refine(sinArg, w[i - 1], w[i], fa, fb));
      fa = fb;
    }
    phaseCrossing(wn);
  }
  // An unstable loop: the margin is the (negative) gain change that would reach the
  // -1 point, read at the crossing nearest to 0 dB with |L| > 1.
  if ((!g.stable || !std::isfinite(gm)) && std::isfinite(gmLow)) {
    gm = gmLow;
    wp = wpLow;
  }
  g.gain_margin_db = gm;
  r.phase_crossover_hz = wp * toHz;

  // -3 dB bandwidth of T: the first frequency where |T|^2 falls through 1/2.
  auto t3 = [&](double x) { return std::norm(m.closed(x)) - 0.5; };
  g.bandwidth_hz = wn * toHz;
  {
    auto t3G = [&](std::size_t i) { return std::norm(Lg[i] / (1.0 + Lg[i])) - 0.5; };
    double fa = t3G(0);
    if (fa <= 0) g.bandwidth_hz = 0.0;
    for (std::size_t i = 1; i < w.size() && fa > 0; ++i) {
      const double fb = t3G(i);
      if (fb <= 0) {
        g.bandwidth_hz = refine(t3, w[i - 1], w[i], fa, fb) * toHz;
        break;
      }
      fa = fb;
    }
  }

  // Velocity gain: lim_{z->1} (z - 1)/T L(z) (seed 001 eq 2 K_v), read where the
  // neglected terms are below rounding; a type-2 loop (integral action) has none.
  const double w0 = wn * 1e-9;
  const cplx z0 = std::polar(1.0, w0 * m.T);
  const cplx kv = (z0 - 1.0) / m.T * m.open(w0);
  g.kv_per_s = m.integral ? kInf : kv.real();
  // Steady following error on a ramp of the feed: lim E(w)/(jw) * f.
  const cplx e0 = m.followingError(w0) / cplx(0.0, w0);
  r.following_error_mm = g.stable ? e0.real() * feed : kInf;

  r.peak_sensitivity_db = 20.0 * std::log10(peakOver(
      w, [&](double x) { return std::abs(m.sensitivity(x)); }, [&](std::size_t i) { return 1.0 / std::abs(1.0 + Lg[i]); }));
  r.peak_closed_db = 20.0 * std::log10(peakOver(
      w, [&](double x) { return std::abs(m.closed(x)); },
      [&](std::size_t i) { return std::abs(Lg[i] / (1.0 + Lg[i])); }));
  if (!g.stable) addNote(g.notes, "closed loop unstable");
  return r;
}

AxisMargins margins(const LoopModel& m) { return analyseAxis(m, 0.0).m; }

std::vector<std::pair<std::string, AxisMargins>> axisMargins(const Scenario& s, const JsonNode* axes) {
  std::vector<std::pair<std::string, AxisMargins>> out;
  for (int a = 0; a < s.naxes(); ++a) {
    const LoopModel m = loopModel(s, a, axes);
    out.emplace_back(m.axis, margins(m));
  }
  return out;
}

FrequencyReport analyseScenario(const Scenario& s, const JsonNode* axes) {
  FrequencyReport r;
  r.feed_mm_s = s.feedParams().rate;
  for (int a = 0; a < s.naxes(); ++a) {
    r.loops.push_back(loopModel(s, a, axes));
    r.axes.push_back(analyseAxis(r.loops.back(), r.feed_mm_s));
  }
  if (r.axes.size() >= 2) {
    const double kx = r.axes[0].m.kv_per_s, ky = r.axes[1].m.kv_per_s;
    if (std::isfinite(kx) && std::isfinite(ky)) r.kv_mismatch = (kx - ky) / (0.5 * (kx + ky));
    // Seed 001 eq 1 on a 45-degree line, fx = fy = f / sqrt 2, with each axis's steady
    // following error per unit velocity (1 / K_v without feed-forward).
    const double f = r.feed_mm_s;
    if (f > 0 && r.axes[0].m.stable && r.axes[1].m.stable) {
      const double rx = r.axes[0].following_error_mm / f, ry = r.axes[1].following_error_mm / f;
      r.line45_contour_error_mm = 0.5 * f * (rx - ry);
    }
    const std::string type = s.path.is_object() ? s.path.value("type", "") : "";
    if ((type == "circle" || type == "arc" || type == "circular_test") && s.path.contains("radius") &&
        s.path["radius"].is_number() && f > 0 && r.axes[0].m.stable && r.axes[1].m.stable) {
      const double R = s.path["radius"].get<double>();
      const double w = f / R;
      if (R > 0 && w < r.loops[0].nyquistRad()) {
        // Each axis follows its reference through H = 1 - E/R: x = R a_x cos(wt + p_x),
        // y = R a_y sin(wt + p_y), so r^2 = R^2/2 (a_x^2 + a_y^2 + Re(..)) and the radii
        // are R^2/2 (a_x^2 + a_y^2 +- |a_x^2 e^{2j p_x} - a_y^2 e^{2j p_y}|) (seed 001
        // eq 8 for identical axes: r = R |T(jw)|).
        const cplx hx = 1.0 - r.loops[0].followingError(w), hy = 1.0 - r.loops[1].followingError(w);
        const double ax2 = std::norm(hx), ay2 = std::norm(hy);
        const double osc = std::abs(hx * hx - hy * hy);  // |a^2 e^{2jp}| = |h^2|
        r.circle_radius_mm = R;
        r.circle_r_max_mm = R * std::sqrt(0.5 * (ax2 + ay2 + osc));
        r.circle_r_min_mm = R * std::sqrt(std::max(0.0, 0.5 * (ax2 + ay2 - osc)));
        r.circle_radius_reduction_mm = R - 0.5 * (r.circle_r_max_mm + r.circle_r_min_mm);
      }
    }
  }
  return r;
}

namespace {

Json num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

Json frequencyJson(const FrequencyReport& r) {
  Json axes = Json::object();
  for (std::size_t i = 0; i < r.axes.size(); ++i) {
    const AxisAnalysis& a = r.axes[i];
    Json j;
    j["phase_margin_deg"] = num(a.m.phase_margin_deg);
    j["gain_margin_db"] = num(a.m.gain_margin_db);
    j["crossover_hz"] = a.m.crossover_hz;
    j["bandwidth_hz"] = a.m.bandwidth_hz;
    j["kv_per_s"] = num(a.m.kv_per_s);
    j["stable"] = a.m.stable;
    j["phase_crossover_hz"] = a.phase_crossover_hz;
    j["peak_sensitivity_db"] = num(a.peak_sensitivity_db);
    j["peak_closed_loop_db"] = num(a.peak_closed_db);
    j["following_error_mm"] = num(a.following_error_mm);
    j["max_pole_radius"] = a.max_pole_radius;
    j["plant"] = r.loops[i].plantType;
    j["notes"] = a.m.notes;
    axes[r.loops[i].axis] = j;
  }
  Json out;
  out["axes"] = axes;
  out["sampling_time_s"] = r.loops.empty() ? 0.0 : r.loops[0].T;
  out["feed_mm_s"] = r.feed_mm_s;
  if (r.axes.size() >= 2) {
    Json mm;
    mm["kv_mismatch"] = r.kv_mismatch;
    mm["line45_contour_error_mm"] = r.line45_contour_error_mm;
    if (r.circle_radius_mm > 0) {
      mm["circle_radius_mm"] = r.circle_radius_mm;
      mm["circle_r_max_mm"] = r.circle_r_max_mm;
      mm["circle_r_min_mm"] = r.circle_r_min_mm;
      mm["circle_radius_reduction_mm"] = r.circle_radius_reduction_mm;
    }
    out["mismatch"] = mm;
  }
  return out;
}

std::string bodeCsv(const FrequencyReport& r, const std::vector<double>& fHz) {
  std::ostringstream os;
  os.precision(9);
  os << "f_hz";
  for (const auto& l : r.loops) os << ',' << l.axis << "_L_db," << l.axis << "_L_deg," << l.axis << "_T_db," << l.axis
                                   << "_T_deg," << l.axis << "_S_db";
  for (const auto& l : r.loops) os << ',' << l.axis << "_E_db";
  os << '\n';
  const std::size_t na = r.loops.size();
  // Unwrapped phases: start from the principal value, then follow continuously.
  std::vector<double> prevL(na, 0.0), prevT(na, 0.0);
  auto unwrap = [](double prev, double now, bool first) {
    if (first) return now;
    double d = now - prev;
    while (d > 180.0) d -= 360.0;
    while (d < -180.0) d += 360.0;
    return prev + d;
  };
  for (std::size_t k = 0; k < fHz.size(); ++k) {
    const double w = 2.0 * kPi * fHz[k];
    os << fHz[k];
    std::vector<double> eDb(na);
    for (std::size_t a = 0; a < na; ++a) {
      const LoopModel& m = r.loops[a];
      const cplx L = m.open(w);
      const cplx Tc = L / (1.0 + L);
      const cplx S = 1.0 / (1.0 + L);
      prevL[a] = unwrap(prevL[a], std::arg(L) * 180.0 / kPi, k == 0);
      prevT[a] = unwrap(prevT[a], std::arg(Tc) * 180.0 / kPi, k == 0);
      os << ',' << 20.0 * std::log10(std::abs(L)) << ',' << prevL[a] << ',' << 20.0 * std::log10(std::abs(Tc)) << ','
         << prevT[a] << ',' << 20.0 * std::log10(std::abs(S));
      eDb[a] = 20.0 * std::log10(std::abs(m.followingError(w)));
    }
    for (double e : eDb) os << ',' << e;
    os << '\n';
  }
  return os.str();
}

}  // namespace cl::freq
