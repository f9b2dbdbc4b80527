#include "capture/identify.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>

#include "control/axis_controller.h"
#include "plant/axis_plant.h"
#include "plant/second_order_plant.h"
#include "sim/axis_runtime.h"

namespace cl::capture {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// One axis of the capture, as the fit sees it.
struct AxisData {
  std::size_t n = 0;
  double T = 1e-3;
  bool openLoop = false;
  std::vector<double> ref, pos, u, refVel, refAcc;
  ModelConfig controller;
};

// The family's fitted keys with a floor each (values are kept positive).
struct Family {
  std::string type;
  std::vector<std::string> keys;
  std::vector<double> floors;
  std::vector<double> ceilings;  // the plant description's maxima
};

Family knownFamily(const std::string& name) {
  if (name == "type1") return {"type1", {"time_constant_s", "gain_per_s"}, {1e-4, 1e-6}, {}};
  if (name == "second_order") return {"second_order", {"inertia_kg_m2", "damping_nm_s"}, {1e-8, 0.0}, {}};
  if (name == "mass_friction")
    return {"mass_friction", {"mass_kg", "viscous", "coulomb_n", "static_n", "stribeck"}, {0.01, 0, 0, 0, 0}, {}};
  throw InputError({}, "unknown plant family '" + name + "' (known: type1, second_order, mass_friction)");
}

// Simulates the axis with `plant` and writes the table positions into xs.
void simulateAxis(const AxisData& d, const ModelConfig& plant, int delay, std::vector<double>& xs,
                  std::vector<double>& ring) {
  xs.resize(d.n);
  ring.assign(static_cast<std::size_t>(delay) + 1, 0.0);
  std::size_t head = 0;
  auto delayed = [&](double u) {
    ring[head] = u;
    head = (head + 1) % ring.size();
    return ring[head];  // the value written `delay` samples ago
  };
  if (d.openLoop) {
    auto p = makePlant(plant, PlantContext{d.T});
    p->reset(d.pos[0]);
    for (std::size_t k = 0; k < d.n; ++k) {
      xs[k] = p->position();
      p->step(delay ? delayed(d.u[k]) : d.u[k], 0.0);
    }
    return;
  }
  AxisSpec spec;
  spec.plant = plant;
  spec.controller = d.controller;
  sim::AxisRuntime rt(spec, d.T);
  rt.reset(d.pos[0]);
  for (std::size_t k = 0; k < d.n; ++k) {
    xs[k] = rt.position();
    double u = rt.control(AxisControlInput{d.ref[k] - rt.measured(), d.refVel[k], d.refAcc[k]});
    rt.step(delay ? delayed(u) : u, 0.0);
  }
}

// Residuals x_sim - x_measured for parameters p = x .* scale (Eigen functor).
struct Residual {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  const AxisData* d = nullptr;
  const Family* fam = nullptr;
  ParamValues base;
  std::vector<double> scale;
  int delay = 0;
  mutable std::vector<double> xs, ring;
  mutable int evaluations = 0;
  const IdentifyOptions* opt = nullptr;  // cancel flag and progress (null: none)
  double progress0 = 0, progressSpan = 0;  // this fit's share of the whole identification

  int inputs() const { return static_cast<int>(scale.size()); }
  int values() const { return static_cast<int>(d->n); }

  ModelConfig config(const Eigen::VectorXd& x) const {
    ModelConfig c{fam->type, base};
    for (std::size_t i = 0; i < scale.size(); ++i)
      c.values.set(fam->keys[i], std::clamp(std::fabs(x[static_cast<Eigen::Index>(i)] * scale[i]), fam->floors[i],
                                            fam->ceilings[i]));
    return c;
  }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    ++evaluations;
    if (opt) {
      if (opt->cancel && opt->cancel->load(std::memory_order_relaxed)) throw Cancelled();
      if (opt->progress && evaluations % 8 == 0)
        opt->progress(progress0 + progressSpan * std::min(1.0, static_cast<double>(evaluations) /
                                                                   std::max(1, opt->maxEvaluations)));
    }
    simulateAxis(*d, config(x), delay, xs, ring);
    for (std::size_t k = 0; k < d->n; ++k) {
      double r = xs[k] - d->pos[k];
      // A diverging trial is a large but finite residual, so the solver steps back.
      f[static_cast<Eigen::Index>(k)] = std::isfinite(r) ? std::clamp(r, -1e4, 1e4) : 1e4;
    }
    return 0;
  }
};

// The first-order velocity loop seen through sampled positions (ZOH input):
//   dx[k+1] = a dx[k] + c1 u[k] + c2 u[k+1],  a = e^{-T/tau},  K T (1 - a) = c1 + c2,
// solved by linear least squares: a seed for the nonlinear fit.
bool arxFirstOrder(const std::vector<double>& x, const std::vector<double>& u, double T, double& tau, double& K) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k + 2 < x.size(); ++k) {
    Eigen::Vector3d phi(x[k + 1] - x[k], u[k], u[k + 1]);
    A += phi * phi.transpose();
    b += phi * (x[k + 2] - x[k + 1]);
  }
  Eigen::Vector3d c = A.ldlt().solve(b);
  double a = c[0];
  if (!(a > 0 && a < 1) || !c.allFinite()) return false;
  tau = -T / std::log(a);
  K = (c[1] + c[2]) / ((1 - a) * T);
  return std::isfinite(tau) && std::isfinite(K) && K > 0;
}

// The drive input: recorded, or what the capture's controller made of the errors.
std::vector<double> inputOf(const AxisData& d) {
  if (d.openLoop) return d.u;
  AxisControllerContext ctx;
  ctx.T = d.T;
  auto c = makeAxisController(d.controller, ctx);
  c->setOutputLimit(std::numeric_limits<double>::infinity());
  std::vector<double> u(d.n);
  for (std::size_t k = 0; k < d.n; ++k) u[k] = c->update(AxisControlInput{d.ref[k] - d.pos[k], d.refVel[k], d.refAcc[k]});
  return u;
}

std::vector<std::vector<double>> seeds(const AxisData& d, const Family& fam, const ParamValues& base) {
  const std::vector<double> u = inputOf(d);
  double tau = 0.05, K = 10.0;
  bool ok = arxFirstOrder(d.pos, u, d.T, tau, K);
  if (fam.type == "type1") return {ok ? std::vector<double>{tau, K} : std::vector<double>{0.05, 10.0}};
  if (fam.type == "second_order") {
    // x'' = g u - beta x': tau = 1/beta, K = g/beta.
    const SecondOrderPlant::Params sp = SecondOrderPlant::fromValues(base);
    const double pitch = sp.pitch, kt = sp.torqueConstant;
    double beta = ok ? 1.0 / tau : 10.0, g = ok ? K / tau : 100.0;
    double J = pitch * kt / (2 * std::numbers::pi * g);
    return {{J, beta * J}};
  }
  // Mass with friction (seed 000 eq 19): for a fixed alpha the acceleration is linear
  // in u, v, sgn v and e^{-alpha |v|} sgn v, with coefficients 1000/m, -1000 B/m,
  // -1000 f_c/m, -1000 f_s/m. Velocity and acceleration from central differences of
  // the positions (moving samples only); the best alpha of a log grid wins.
  std::vector<double> vel, accel, uu;
  for (std::size_t k = 1; k + 1 < d.n; ++k) {
    double v = (d.pos[k + 1] - d.pos[k - 1]) / (2 * d.T);
    if (std::fabs(v) < 1e-6) continue;
    vel.push_back(v);
    accel.push_back((d.pos[k + 1] - 2 * d.pos[k] + d.pos[k - 1]) / (d.T * d.T));
    uu.push_back(0.5 * (u[k - 1] + u[k]));
  }
  // The best alpha of the grid is the start. (The Stribeck pair f_s, alpha is seen
  // only near reversals and the simulation-error fit has local minima there; more
  // starts did not find the true one reliably and cost seconds.)
  struct Start {
    double res;
    std::vector<double> p;
  };
  std::vector<Start> starts;
  for (double alpha = 0.01; alpha < 200; alpha *= 1.5) {
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    Eigen::Vector4d b = Eigen::Vector4d::Zero();
    double aa = 0;
    for (std::size_t i = 0; i < vel.size(); ++i) {
      const double sg = vel[i] > 0 ? 1.0 : -1.0;
      Eigen::Vector4d phi(uu[i], vel[i], sg, std::exp(-alpha * std::fabs(vel[i])) * sg);
      A += phi * phi.transpose();
      b += phi * accel[i];
      aa += accel[i] * accel[i];
    }
    Eigen::Vector4d c = A.ldlt().solve(b);
    if (!c.allFinite() || !(c[0] > 0)) continue;
    const double res = aa - 2 * c.dot(b) + c.dot(A * c);
    const double m = 1000.0 / c[0];
    const double B = -c[1] * m / 1000, fc = -c[2] * m / 1000, fs = -c[3] * m / 1000;
    starts.push_back({res, {m, std::max(B, 1e-5), std::max(fc, 1e-3), std::max(fs, 1e-3), alpha}});
  }
  if (starts.empty()) return {{1.0, 1e-3, 0.1, 0.05, 1.0}};
  std::vector<std::vector<double>> out;
  auto best = std::min_element(starts.begin(), starts.end(), [](const Start& a, const Start& b) { return a.res < b.res; });
  out.push_back(best->p);
  return out;
}

Family family(const std::string& name) {
  Family f = knownFamily(name);
  const ModelDesc* desc = findModel(plantDescs(), f.type);
  for (const auto& k : f.keys) f.ceilings.push_back(desc->find(k)->max);
  return f;
}

std::string statusText(Eigen::LevenbergMarquardtSpace::Status s) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (s) {
    case RelativeReductionTooSmall: return "relative reduction of the sum of squares below ftol";
    case RelativeErrorTooSmall: return "relative change of the parameters below xtol";
    case RelativeErrorAndReductionTooSmall: return "sum of squares and parameters converged";
    case CosinusTooSmall: return "residuals orthogonal to the Jacobian";
    case TooManyFunctionEvaluation: return "too many function evaluations";
    case FtolTooSmall: return "no further reduction possible (ftol)";
    case XtolTooSmall: return "no further improvement possible (xtol)";
    case GtolTooSmall: return "residuals orthogonal to the Jacobian (gtol)";
    default: return "improper input";
  }
}

struct FitOut {
  Eigen::VectorXd x;
  double ssr = 0;
  bool converged = false;
  std::string status;
  int evaluations = 0;
};

FitOut fitOnce(const Residual& proto, const std::vector<double>& p0, int maxEvaluations) {
  Residual f = proto;
  f.scale = p0;
  for (double& s : f.scale) s = std::max(std::fabs(s), 1e-12);
  Eigen::NumericalDiff<Residual, Eigen::Central> nd(f);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Residual, Eigen::Central>> lm(nd);
  lm.parameters.ftol = 1e-15;
  lm.parameters.xtol = 1e-13;
  lm.parameters.gtol = 0.0;
  lm.parameters.maxfev = maxEvaluations;
  Eigen::VectorXd x = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(p0.size()));
  auto st = lm.minimize(x);
  FitOut out;
  out.x = x;
  out.status = statusText(st);
  using namespace Eigen::LevenbergMarquardtSpace;
  out.converged = x.allFinite() && st != TooManyFunctionEvaluation && st != ImproperInputParameters;
  Eigen::VectorXd r(f.values());
  f(x, r);
  out.ssr = r.squaredNorm();
  out.evaluations = static_cast<int>(lm.nfev) + static_cast<int>(lm.njev) * 2 * f.inputs();
  return out;
}

AxisData axisData(const LoadedCapture& c, int a) {
  const CaptureData& cd = c.data;
  AxisData d;
  d.n = cd.size();
  d.T = cd.nominalT;
  d.openLoop = cd.hasU;
  d.ref = cd.ref[a];
  d.pos = cd.pos[a];
  if (cd.hasU) d.u = cd.u[a];
  d.refVel.assign(d.n, 0.0);
  d.refAcc.assign(d.n, 0.0);
  for (std::size_t k = 1; k + 1 < d.n; ++k) {
    double dt = cd.t[k + 1] - cd.t[k - 1];
    if (dt <= 0) continue;
    d.refVel[k] = (d.ref[k + 1] - d.ref[k - 1]) / dt;
    d.refAcc[k] = 4 * (d.ref[k + 1] - 2 * d.ref[k] + d.ref[k - 1]) / (dt * dt);
  }
  if (!c.axes.empty()) d.controller = c.axes[static_cast<std::size_t>(a)].controller;
  return d;
}

AxisFit fitAxis(const LoadedCapture& c, int a, const IdentifyOptions& opt, const Family& fam) {
  const double axisShare = 1.0 / std::max(1, c.data.naxes);
  AxisData d = axisData(c, a);
  if (!d.openLoop && c.axes.empty())
    throw InputError(SourceLoc{c.fileName, 0, 0},
                     "identify: the capture has no drive input (ux, uy) and no \"axes\" with the controllers; "
                     "closed-loop identification needs the controller");
  // Base values: the capture's own plant of this family (saturation, pitch ...),
  // else the family's defaults.
  ParamValues base;
  const ModelDesc* desc = findModel(plantDescs(), fam.type);
  if (!c.axes.empty() && c.axisHasPlant[static_cast<std::size_t>(a)] &&
      c.axes[static_cast<std::size_t>(a)].plant.type == fam.type)
    base = c.axes[static_cast<std::size_t>(a)].plant.values;
  else
    base = defaultValues(*desc);
  Residual proto;
  proto.d = &d;
  proto.fam = &fam;
  proto.base = base;
  proto.opt = &opt;
  std::vector<std::vector<double>> starts = seeds(d, fam, base);
  for (auto& p0 : starts)
    for (std::size_t i = 0; i < p0.size(); ++i) p0[i] = std::max(p0[i], std::max(fam.floors[i], 1e-6));

  AxisFit best;
  best.axis = std::string(1, "xyz"[a]);
  double bestSsr = std::numeric_limits<double>::infinity();
  FitOut bestOut;
  std::vector<double> p0 = starts.front();
  int evaluations = 0;
  const double fitShare = axisShare / (static_cast<double>(opt.maxDeadTimeSamples + 1) * starts.size());
  int fitIndex = 0;
  for (int delay = 0; delay <= opt.maxDeadTimeSamples; ++delay) {
    proto.delay = delay;
    for (const auto& start : starts) {
      proto.progress0 = a * axisShare + fitIndex++ * fitShare;
      proto.progressSpan = fitShare;
      FitOut o = fitOnce(proto, start, opt.maxEvaluations);
      evaluations += o.evaluations;
      if (o.ssr < bestSsr || !std::isfinite(bestSsr)) {
        bestSsr = o.ssr;
        bestOut = o;
        best.deadTimeSamples = delay;
        p0 = start;
      }
    }
  }
  Residual f = proto;
  f.delay = best.deadTimeSamples;
  f.scale = p0;
  for (double& s : f.scale) s = std::max(std::fabs(s), 1e-12);
  best.keys = fam.keys;
  best.openLoop = d.openLoop;
  best.converged = bestOut.converged;
  best.status = bestOut.status;
  best.evaluations = evaluations;
  best.deadTimeS = best.deadTimeSamples * d.T;
  best.plant = f.config(bestOut.x);
  for (const auto& k : fam.keys) best.params.push_back(best.plant.values.get(k));

  // Standard errors from the Jacobian at the solution: cov = s^2 (J^T J)^-1 with
  // s^2 = SSR / (N - p), J with respect to the parameters themselves.
  const Eigen::Index p = static_cast<Eigen::Index>(fam.keys.size());
  Eigen::NumericalDiff<Residual, Eigen::Central> nd(f);
  Eigen::MatrixXd J(static_cast<Eigen::Index>(d.n), p);
  Eigen::VectorXd x = bestOut.x;
  nd.df(x, J);
  for (Eigen::Index i = 0; i < p; ++i) J.col(i) /= f.scale[static_cast<std::size_t>(i)];
  Eigen::MatrixXd JtJ = J.transpose() * J;
  Eigen::VectorXd r(static_cast<Eigen::Index>(d.n));
  f(x, r);
  const double dof = std::max(1.0, static_cast<double>(d.n) - static_cast<double>(p));
  const double s2 = r.squaredNorm() / dof;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
  Eigen::MatrixXd cov = lu.isInvertible() ? Eigen::MatrixXd(lu.inverse() * s2) : Eigen::MatrixXd();
  for (Eigen::Index i = 0; i < p; ++i)
    best.stdErr.push_back(cov.size() && cov(i, i) >= 0 ? std::sqrt(cov(i, i)) : kNaN);

  // NRMSE: residual against what the model has to explain (the tracking error in
  // closed loop, the motion about its mean in open loop).
  double ss = 0, mean = 0;
  for (std::size_t k = 0; k < d.n; ++k) mean += d.pos[k];
  mean /= static_cast<double>(d.n);
  for (std::size_t k = 0; k < d.n; ++k) {
    double q = d.openLoop ? d.pos[k] - mean : d.ref[k] - d.pos[k];
    ss += q * q;
  }
  best.rmsResidualMm = std::sqrt(r.squaredNorm() / static_cast<double>(d.n));
  const double denom = std::sqrt(ss / static_cast<double>(d.n));
  best.nrmse = denom > 0 ? best.rmsResidualMm / denom : best.rmsResidualMm;
  return best;
}

Json finiteOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

bool Identification::converged() const {
  return std::all_of(axes.begin(), axes.end(), [](const AxisFit& a) { return a.converged; });
}

Identification identify(const LoadedCapture& c, const IdentifyOptions& opt) {
  Family fam = family(opt.family);
  Identification id;
  for (int a = 0; a < c.data.naxes; ++a) id.axes.push_back(fitAxis(c, a, opt, fam));
  if (opt.progress) opt.progress(1.0);
  return id;
}

Json fitJson(const Identification& id, const IdentifyOptions& opt) {
  Json axes = Json::object();
  for (const auto& f : id.axes) {
    Json params = Json::object(), se = Json::object();
    for (std::size_t i = 0; i < f.keys.size(); ++i) {
      params[f.keys[i]] = f.params[i];
      se[f.keys[i]] = finiteOrNull(f.stdErr[i]);
    }
    Json a{{"params", params},
           {"std_err", se},
           {"nrmse", f.nrmse},
           {"rms_residual_mm", f.rmsResidualMm},
           {"loop", f.openLoop ? "open" : "closed"},
           {"converged", f.converged},
           {"solver_status", f.status},
           {"evaluations", f.evaluations},
           {"poor_fit", f.nrmse > Identification::kPoorNrmse}};
    if (opt.maxDeadTimeSamples > 0) a["dead_time_s"] = f.deadTimeS;
    axes[f.axis] = a;
  }
  return Json{{"plant", opt.family}, {"axes", axes}, {"converged", id.converged()}};
}

Json identifiedScenarioJson(const LoadedCapture& c, const Identification& id) {
  const CaptureData& d = c.data;
  Json s = Json::object();
  s["name"] = "identified from " + c.name;
  s["description"] = "Plants fitted by contourlab-cli identify to " + c.spec.file +
                     "; controllers and path as in the capture.";
  s["sampling_time_s"] = d.nominalT;
  if (!c.path.is_null()) {
    Json p = c.path;
    // A relative file name would not resolve from the output folder.
    if (p.is_object() && p.contains("file") && p["file"].is_string()) {
      std::filesystem::path f = p["file"].get<std::string>();
      if (f.is_relative() && !c.baseDir.empty())
        p["file"] = std::filesystem::absolute(std::filesystem::path(c.baseDir) / f).lexically_normal().string();
    }
    s["path"] = p;
  } else {
    // The commanded samples, thinned to at most about 2000 corners.
    const std::size_t step = std::max<std::size_t>(1, d.size() / 2000);
    Json pts = Json::array();
    geo::Vec3 last(1e300, 0, 0);
    for (std::size_t k = 0; k < d.size(); k += step) {
      geo::Vec3 q = geo::Vec3::Zero();
      for (int a = 0; a < d.naxes; ++a) q[a] = d.ref[a][k];
      if ((q - last).norm() <= 1e-6) continue;
      Json pt = Json::array();
      for (int a = 0; a < d.naxes; ++a) pt.push_back(q[a]);
      pts.push_back(pt);
      last = q;
    }
    s["path"] = Json{{"type", "polyline"}, {"points", pts}};
  }
  // The feed: median commanded speed over the moving samples.
  std::vector<double> speeds;
  for (std::size_t k = 1; k < d.size(); ++k) {
    double dt = d.t[k] - d.t[k - 1], ds2 = 0;
    for (int a = 0; a < d.naxes; ++a) ds2 += std::pow(d.ref[a][k] - d.ref[a][k - 1], 2);
    if (dt > 0 && ds2 > 0) speeds.push_back(std::sqrt(ds2) / dt);
  }
  double feed = 10.0;
  if (!speeds.empty()) {
    std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(speeds.size() / 2), speeds.end());
    feed = speeds[speeds.size() / 2];
  }
  s["feed"] = Json{{"rate_mm_s", feed}, {"profile", "constant"}};
  Json axes = Json::object();
  for (std::size_t a = 0; a < id.axes.size(); ++a) {
    const AxisFit& f = id.axes[a];
    Json ax = Json::object();
    ax["plant"] = writeParams(f.plant, *findModel(plantDescs(), f.plant.type));
    ModelConfig ctrl = c.axes.empty() ? ModelConfig{"pid", defaultValues(*findModel(axisControllerDescs(), "pid"))}
                                      : c.axes[a].controller;
    ax["controller"] = writeParams(ctrl, *findModel(axisControllerDescs(), ctrl.type));
    axes[f.axis] = ax;
  }
  s["axes"] = axes;
  if (!c.compareEstimators.empty()) s["compare_estimators"] = c.compareEstimators;
  return s;
}

std::string identifyReport(const Identification& id) {
  std::ostringstream o;
  o.precision(6);
  for (const auto& f : id.axes) {
    o << "axis " << f.axis << " (" << (f.openLoop ? "open loop, recorded drive input" : "closed loop through the controller")
      << "): " << (f.converged ? "converged" : "DID NOT CONVERGE") << " (" << f.status << ")\n";
    for (std::size_t i = 0; i < f.keys.size(); ++i) {
      o << "  " << f.keys[i] << " = " << f.params[i];
      if (std::isfinite(f.stdErr[i])) o << " +- " << f.stdErr[i];
      else o << " (not determined by the data)";
      o << "\n";
    }
    if (f.deadTimeSamples > 0) o << "  dead time = " << f.deadTimeS << " s\n";
    o << "  NRMSE " << f.nrmse << ", rms residual " << f.rmsResidualMm << " mm\n";
    if (f.nrmse > Identification::kPoorNrmse)
      o << "  POOR FIT: NRMSE " << f.nrmse << " > " << Identification::kPoorNrmse
        << " - this plant family does not explain the recording; try another --plant\n";
  }
  return o.str();
}

}  // namespace cl::capture
