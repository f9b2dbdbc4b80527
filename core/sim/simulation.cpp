// The simulation loop: interpolator -> per-axis controllers (+ contour controller)
// -> plants, sample by sample, with the exact (real) contour error of every
// sample and the compared estimators evaluated on the finished run.
#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "analysis/machine_errors.h"
#include "control/axis_controller.h"
#include "control/contour_controller.h"
#include "estimate/contour_estimator.h"
#include "gcode/path_import.h"
#include "geometry/path_json.h"
#include "motion/interpolator.h"
#include "plant/axis_plant.h"
#include "sim/axis_runtime.h"
#include "sim/disturbance.h"

namespace cl {

std::unique_ptr<geo::Curve> buildScenarioPath(const Scenario& s, const JsonNode* located) {
  geo::PathFileImporter importer = [](const JsonNode& n, std::string_view type, const std::string& base) {
    return io::importPath(n, type, base);
  };
  if (located) return geo::buildPath(*located, s.baseDir, importer);
  // Without the file, wrap the object so that messages still say "path.radius".
  auto doc = JsonDoc::fromJson(Json{{"path", s.path}}, "");
  return geo::buildPath(doc->root().at("path"), s.baseDir, importer);
}

ErrorStats errorStats(const std::vector<double>& e, const std::vector<char>* counted) {
  ErrorStats st;
  double sum = 0, sq = 0, peak = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (counted && !(*counted)[k]) continue;
    double a = std::fabs(e[k]);
    sum += a;
    sq += e[k] * e[k];
    peak = std::max(peak, a);
    ++n;
  }
  if (n == 0) return st;
  st.peak = peak;
  st.mean = sum / static_cast<double>(n);
  st.ise = sq;
  st.rms = std::sqrt(sq / static_cast<double>(n));
  return st;
}

namespace {

motion::InterpolatorSettings interpolatorSettings(const Scenario& s) {
  motion::InterpolatorSettings st;
  const ParamValues& f = s.feed;
  st.feed = f.get("rate_mm_s");
  st.rapidFeed = f.get("rapid_mm_s");
  const std::string& prof = f.text("profile");
  st.limits.profile = prof == "trapezoid" ? motion::Profile::Trapezoid
                      : prof == "scurve"  ? motion::Profile::SCurve
                                          : motion::Profile::Constant;
  st.limits.accel = f.get("accel_mm_s2");
  st.limits.jerk = f.get("jerk_mm_s3");
  const std::string& mode = f.text("interpolation");
  st.mode = mode == "taylor1"   ? motion::StepMode::Taylor1
            : mode == "taylor2" ? motion::StepMode::Taylor2
                                : motion::StepMode::ArcLength;
  st.chordTolerance = f.get("chord_tolerance_mm");
  st.cornerStopDeg = f.get("corner_stop_deg");
  return st;
}

std::string unstableMessage(double limit, double t) {
  std::ostringstream m;
  m << "unstable: |error| exceeded " << limit << " mm at t = " << t << " s";
  return m.str();
}

void resizeTrace(Trace& tr, std::size_t n, int naxes, std::size_t nModels) {
  auto res = [n](std::vector<double>& v) { v.assign(n, 0.0); };
  tr.naxes = naxes;
  res(tr.t);
  res(tr.refU);
  res(tr.epsReal);
  res(tr.epsRealSigned);
  res(tr.nearestU);
  res(tr.epsControl);
  for (int a = 0; a < 3; ++a) {
    std::vector<double>* arrays[] = {&tr.ref[a], &tr.refVel[a], &tr.refAcc[a], &tr.pos[a], &tr.meas[a], &tr.err[a], &tr.u[a]};
    for (auto* v : arrays) {
      if (a < naxes) res(*v);
      else v->clear();
    }
  }
  tr.models.resize(nModels);
}

}  // namespace

SimResult simulate(const Scenario& s, const SimOptions& opt) {
  auto path = buildScenarioPath(s);
  return simulate(s, *path, opt);
}

SimResult simulate(const Scenario& s, const geo::Curve& path, const SimOptions& opt) {
  const double T = s.T();
  const int naxes = s.naxes();
  if (naxes < 2 || naxes > 3) throw InputError({}, "axes: need x and y (and optionally z)");
  if (path.dim() == 3 && naxes < 3) throw InputError({}, "the path is 3-D but the scenario has no z axis");

  motion::ReferencePath ref;
  try {
    ref = motion::interpolate(path, interpolatorSettings(s), T);
  } catch (const std::invalid_argument& e) {
    throw InputError({}, std::string("feed: ") + e.what());
  }
  const std::size_t nRef = ref.size();
  const std::size_t nSettle = static_cast<std::size_t>(std::llround(s.sim.get("settle_time_s") / T));
  const std::size_t N = nRef + nSettle;
  const double divergence = s.sim.get("divergence_limit_mm");

  std::vector<sim::AxisRuntime> axes;
  axes.reserve(naxes);
  for (int a = 0; a < naxes; ++a) axes.emplace_back(s.axes[a], T);

  std::unique_ptr<ContourController> cc = makeContourController(s.contourController);
  const bool hasCC = s.contourController.type != "none";
  std::unique_ptr<ContourEstimator> est;
  if (s.estimator != "none") est = makeEstimator(ModelConfig{s.estimator, s.estimatorParams});
  const bool runEstimator = est && (!hasCC || cc->needsEstimate());

  sim::Disturbance dist(s, T);

  EstimatorContext ectx;
  ectx.curve = &path;
  ectx.T = T;
  ectx.naxes = naxes;
  ectx.knots = &ref.p;
  ectx.knotU = &ref.u;
  ContourControllerContext cctx{T, naxes, &path, s.baseDir};

  // Samples whose reference is on a rapid move of a G-code path are simulated but
  // left out of the metrics: contour accuracy is a property of feed moves.
  std::vector<char> counted;
  const std::vector<char>* mask = nullptr;
  if (const auto* seg = path.segments(); seg && !seg->empty()) {
    counted.assign(N, 1);
    bool any = false;
    for (std::size_t k = 0; k < N; ++k) {
      double u = ref.u[std::min(k, nRef - 1)];
      std::size_t i = std::min(seg->size() - 1, static_cast<std::size_t>(std::max(0.0, std::floor(u))));
      // At a joint the knot belongs to the piece it is travelling into.
      if ((*seg)[i].kind == geo::SegmentInfo::Kind::Rapid) {
        counted[k] = 0;
        any = true;
      }
    }
    if (any) mask = &counted;
  }

  SimResult res;
  Trace& tr = res.trace;
  const int passes = s.iterations();
  geo::NearestTracker tracker(path);

  for (int pass = 1; pass <= passes; ++pass) {
    resizeTrace(tr, N, naxes, s.compareEstimators.size());
    for (int a = 0; a < naxes; ++a) axes[a].reset(ref.p[0][a]);
    if (est) est->reset(ectx);
    cc->reset(cctx, pass > 1);
    dist.reset();
    tracker.reset();
    Vec3 prevMeas = ref.p[0];
    for (int a = naxes; a < 3; ++a) prevMeas[a] = 0;

    for (std::size_t k = 0; k < N; ++k) {
      if ((k & 4095) == 0) {
        if (opt.cancel && opt.cancel->load(std::memory_order_relaxed)) throw Cancelled();
        if (opt.progress)
          opt.progress((static_cast<double>(pass - 1) + static_cast<double>(k) / static_cast<double>(N)) /
                       passes);
      }
      const std::size_t kr = std::min(k, nRef - 1);
      const bool settling = k >= nRef;
      SampleState st;
      st.k = static_cast<int>(k);
      st.t = static_cast<double>(k) * T;
      st.naxes = naxes;
      st.ref = ref.p[kr];
      st.refVel = settling ? Vec3::Zero() : ref.vel[kr];
      st.refAcc = settling ? Vec3::Zero() : ref.acc[kr];
      st.refU = ref.u[kr];
      Vec3 truePos = Vec3::Zero();
      for (int a = 0; a < naxes; ++a) {
        truePos[a] = axes[a].position();
        st.pos[a] = axes[a].measured();
      }
      st.vel = k > 0 ? Vec3((st.pos - prevMeas) / T) : Vec3::Zero();
      st.err = st.ref - st.pos;
      prevMeas = st.pos;

      ContourEstimate ce;
      if (runEstimator) ce = est->update(st);
      Vec3 errAdd = Vec3::Zero(), outAdd = Vec3::Zero();
      if (hasCC) errAdd = cc->errorCorrection(st, ce);
      Vec3 u = Vec3::Zero();
      for (int a = 0; a < naxes; ++a)
        u[a] = axes[a].control(AxisControlInput{st.err[a] + errAdd[a], st.refVel[a], st.refAcc[a]});
      if (hasCC) {
        outAdd = cc->outputCorrection(st, ce, u);
        u += outAdd;
      }

      // The real contour error: exact distance from the true tool position to the path.
      geo::Nearest nr = tracker(truePos);
      Vec3 tq = path.tangent(nr.u);
      Vec3 toPath = nr.point - truePos;
      double side = toPath.x() * -tq.y() + toPath.y() * tq.x();  // (Q - P) . left normal
      double epsSigned = side < 0 ? -nr.distance : nr.distance;

      tr.t[k] = st.t;
      tr.refU[k] = st.refU;
      tr.epsReal[k] = nr.distance;
      tr.epsRealSigned[k] = epsSigned;
      tr.nearestU[k] = nr.u;
      tr.epsControl[k] = ce.eps;

      Vec3 d = dist.force(st);
      for (int a = 0; a < naxes; ++a) {
        double applied = axes[a].step(u[a], d[a]);
        double e = st.ref[a] - truePos[a];
        tr.ref[a][k] = st.ref[a];
        tr.refVel[a][k] = st.refVel[a];
        tr.refAcc[a][k] = st.refAcc[a];
        tr.pos[a][k] = truePos[a];
        tr.meas[a][k] = st.pos[a];
        tr.err[a][k] = e;
        tr.u[a][k] = applied;
        if (!(std::fabs(e) <= divergence)) throw UnstableError(unstableMessage(divergence, st.t));
      }
    }
    analysis::applyMachineErrors(s.machine, path, tr);  // stage: table -> actual tool position
    PassMetrics pm;
    pm.pass = pass;
    pm.contour = errorStats(tr.epsReal, mask);
    res.metrics.iterations.push_back(pm);
    cc->endPass(pass);
  }
  if (opt.progress) opt.progress(1.0);

  // Compared models, evaluated on the finished run in one call each.
  TraceView view;
  view.n = tr.size();
  view.naxes = naxes;
  view.T = T;
  view.t = tr.t.data();
  view.refU = tr.refU.data();
  for (int a = 0; a < naxes; ++a) {
    view.ref[a] = tr.ref[a].data();
    view.refVel[a] = tr.refVel[a].data();
    view.refAcc[a] = tr.refAcc[a].data();
    view.pos[a] = tr.meas[a].data();
  }
  Metrics& m = res.metrics;
  for (std::size_t i = 0; i < s.compareEstimators.size(); ++i) {
    const std::string& name = s.compareEstimators[i];
    const ModelDesc* d = findModel(estimatorDescs(), name);
    ParamValues pv = (name == s.estimator) ? s.estimatorParams : defaultValues(*d);
    auto e = makeEstimator(ModelConfig{name, pv});
    e->reset(ectx);
    tr.models[i].name = name;
    e->runBatch(view, tr.models[i].eps);
    Metrics::EstimatorScore sc;
    sc.name = name;
    for (std::size_t k = 0; k < tr.size(); ++k) {
      if (mask && !counted[k]) continue;
      double diff = tr.models[i].eps[k] - tr.epsRealSigned[k];
      sc.peakDiff = std::max(sc.peakDiff, std::fabs(diff));
      sc.iseDiff += diff * diff;
    }
    m.estimators.push_back(sc);
  }

  m.samples = tr.size();
  m.contour = errorStats(tr.epsReal, mask);
  m.feedSamples = mask ? static_cast<std::size_t>(std::count(counted.begin(), counted.end(), 1)) : tr.size();
  for (int a = 0; a < naxes; ++a) {
    m.tracking[a] = errorStats(tr.err[a], mask);
    ErrorStats ue = errorStats(tr.u[a]);
    m.effortRms[a] = ue.rms;
    m.effortPeak[a] = ue.peak;
  }
  m.pathLength = ref.length;
  m.duration = tr.t.empty() ? 0 : tr.t.back();
  m.maxChordError = ref.maxChordError;
  if (!opt.recordTrace) res.trace = Trace{};
  return res;
}

}  // namespace cl
