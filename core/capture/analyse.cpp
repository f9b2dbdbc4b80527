#include "capture/analyse.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "estimate/contour_estimator.h"
#include "gcode/spline_math.h"
#include "geometry/curves.h"
#include "io/results_io.h"

namespace cl::capture {

namespace {

Vec3 at(const std::vector<double>* v, int naxes, std::size_t k) {
  Vec3 p = Vec3::Zero();
  for (int a = 0; a < naxes; ++a) p[a] = v[a][k];
  return p;
}

// Seconds to a short text for messages.
std::string mm(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

}  // namespace

std::unique_ptr<geo::Curve> commandedPath(const CaptureData& d, bool spline) {
  std::vector<Vec3> pts;
  pts.reserve(d.size());
  for (std::size_t k = 0; k < d.size(); ++k) {
    Vec3 p = at(d.ref, d.naxes, k);
    if (pts.empty() || (p - pts.back()).norm() > 1e-9) pts.push_back(p);
  }
  if (pts.size() < 2)
    throw InputError(SourceLoc{d.file, d.line.front(), 1}, "the commanded positions never move: no path to compare with");
  // Recorded numbers can be wild (a glitch of 1e93 mm is finite): the interpolating
  // spline through them can overflow. That is the recording's fault, said at it.
  try {
    if (!spline) return geo::makePolyline(pts);
    gcode::Spline s = gcode::interpolateSpline(pts);
    return geo::makeBSpline(s.degree, s.points, s.knots);
  } catch (const geo::GeometryError& e) {
    throw InputError(SourceLoc{d.file, d.line.front(), 1},
                     std::string("no ") + (spline ? "interpolating spline" : "polyline") +
                         " through the commanded positions: " + e.what() +
                         (spline ? " (a wild sample? the polyline reading needs no interpolation)" : ""));
  }
}

Analysis analyseCapture(const LoadedCapture& c, const AnalyseOptions& opt) {
  const CaptureData& d = c.data;
  const int naxes = d.naxes;
  const std::size_t N = d.size();
  Analysis an;
  an.scenario.name = c.name;
  for (int a = 0; a < naxes; ++a) {
    AxisSpec s;
    s.name = std::string(1, "xyz"[a]);
    an.scenario.axes.push_back(s);
  }
  an.scenario.compareEstimators = c.compareEstimators;
  an.path = c.curve ? c.curve : std::shared_ptr<const geo::Curve>(commandedPath(d, opt.spline || c.spline));
  const geo::Curve& path = *an.path;
  if (path.dim() == 3 && naxes < 3)
    throw InputError(c.pathLoc, "the path is 3-D but the recording has no z axis");

  Trace& tr = an.result.trace;
  tr.naxes = naxes;
  tr.t = d.t;
  auto zeros = [N](std::vector<double>& v) { v.assign(N, 0.0); };
  zeros(tr.refU);
  zeros(tr.epsReal);
  zeros(tr.epsRealSigned);
  zeros(tr.nearestU);
  zeros(tr.epsControl);
  for (int a = 0; a < naxes; ++a) {
    tr.ref[a] = d.ref[a];
    tr.pos[a] = d.pos[a];
    tr.meas[a] = d.pos[a];
    if (d.hasU) tr.u[a] = d.u[a];
    else zeros(tr.u[a]);
    zeros(tr.err[a]);
    zeros(tr.refVel[a]);
    zeros(tr.refAcc[a]);
    for (std::size_t k = 0; k < N; ++k) tr.err[a][k] = d.ref[a][k] - d.pos[a][k];
  }

  // Where each commanded sample lies on the path: its parameter, arc length and
  // curvature (the interpolator's knots of a simulated run).
  std::vector<Vec3> knots(N);
  std::vector<double> s(N), kappa(N);
  geo::NearestTracker refTracker(path);
  for (std::size_t k = 0; k < N; ++k) {
    knots[k] = at(d.ref, naxes, k);
    geo::Nearest nr = refTracker(knots[k]);
    tr.refU[k] = nr.u;
    s[k] = path.lengthAt(nr.u);
  }
  // Reference velocity and acceleration from the path's tangent and curvature at
  // each knot with the speed the commanded samples move at (central differences of
  // arc length over the recorded time stamps, kept as recorded).
  std::vector<double> v(N);
  for (std::size_t k = 0; k < N; ++k) {
    std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 < N ? k + 1 : k;
    double dt = d.t[b] - d.t[a];
    v[k] = dt > 0 ? (s[b] - s[a]) / dt : 0.0;
  }
  // The record ends with the motion: its last sample is at rest, as the
  // interpolator's last knot is (its profile has ended there).
  v[N - 1] = 0.0;
  for (std::size_t k = 0; k < N; ++k) {
    std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 < N ? k + 1 : k;
    double dt = d.t[b] - d.t[a];
    double acc = dt > 0 ? (v[b] - v[a]) / dt : 0.0;
    Vec3 p, d1, d2;
    path.eval(tr.refU[k], p, d1, d2);
    double n1 = d1.norm();
    if (n1 == 0) continue;
    Vec3 tan = d1 / n1;
    Vec3 kvec = (d2 - d2.dot(tan) * tan) / (n1 * n1);  // curvature vector, as the interpolator
    kappa[k] = kvec.norm();
    Vec3 vel = v[k] * tan, ac = acc * tan + v[k] * v[k] * kvec;
    for (int i = 0; i < naxes; ++i) {
      tr.refVel[i][k] = vel[i];
      tr.refAcc[i][k] = ac[i];
    }
  }

  // The real contour error: exact distance of each actual position from the path;
  // the first query is the global nearest point, so the capture is aligned to the
  // path wherever along it the recording starts.
  geo::NearestTracker tracker(path);
  double closest = std::numeric_limits<double>::infinity();
  std::size_t closestK = 0;
  for (std::size_t k = 0; k < N; ++k) {
    Vec3 q = at(d.pos, naxes, k);
    geo::Nearest nr = tracker(q);
    Vec3 tq = path.tangent(nr.u);
    Vec3 toPath = nr.point - q;
    double side = toPath.x() * -tq.y() + toPath.y() * tq.x();  // SPEC section 9 sign, as simulation.cpp
    tr.epsReal[k] = nr.distance;
    tr.epsRealSigned[k] = side < 0 ? -nr.distance : nr.distance;
    tr.nearestU[k] = nr.u;
    if (nr.distance < closest) {
      closest = nr.distance;
      closestK = k;
    }
  }
  if (!(closest <= opt.maxDistanceMm)) {
    SourceLoc where = c.curve ? c.pathLoc : SourceLoc{d.file, d.line[closestK], 1};
    throw InputError(where, "the actual positions never come within " + mm(opt.maxDistanceMm) +
                                " mm of the commanded path (closest " + mm(closest) + " mm at " + d.file +
                                " line " + std::to_string(d.line[closestK]) +
                                "): wrong path, units or offset?");
  }

  // Rapid moves of a G-code path are left out of the metrics, as in a simulated run.
  std::vector<char> counted;
  const std::vector<char>* mask = nullptr;
  if (const auto* seg = path.segments(); seg && !seg->empty()) {
    counted.assign(N, 1);
    bool any = false;
    for (std::size_t k = 0; k < N; ++k) {
      std::size_t i = std::min(seg->size() - 1, static_cast<std::size_t>(std::max(0.0, std::floor(tr.refU[k]))));
      if ((*seg)[i].kind == geo::SegmentInfo::Kind::Rapid) {
        counted[k] = 0;
        any = true;
      }
    }
    if (any) mask = &counted;
  }

  // Compared estimators on the recorded run, one batch call each.
  EstimatorContext ectx;
  ectx.curve = &path;
  ectx.T = d.nominalT;
  ectx.naxes = naxes;
  ectx.knots = &knots;
  ectx.knotU = &tr.refU;
  TraceView view;
  view.n = N;
  view.naxes = naxes;
  view.T = d.nominalT;
  view.t = tr.t.data();
  view.refU = tr.refU.data();
  for (int a = 0; a < naxes; ++a) {
    view.ref[a] = tr.ref[a].data();
    view.refVel[a] = tr.refVel[a].data();
    view.refAcc[a] = tr.refAcc[a].data();
    view.pos[a] = tr.meas[a].data();
  }
  Metrics& m = an.result.metrics;
  tr.models.resize(c.compareEstimators.size());
  for (std::size_t i = 0; i < c.compareEstimators.size(); ++i) {
    const std::string& name = c.compareEstimators[i];
    auto e = makeEstimator(ModelConfig{name, defaultValues(*findModel(estimatorDescs(), name))});
    if (naxes == 3 && path.dim() == 3 && !e->supports3D())
      throw InputError(SourceLoc{c.fileName, 0, 0}, "estimator '" + name + "' is 2-D only and the path is 3-D");
    e->reset(ectx);
    tr.models[i].name = name;
    e->runBatch(view, tr.models[i].eps);
    Metrics::EstimatorScore sc;
    sc.name = name;
    for (std::size_t k = 0; k < N; ++k) {
      if (mask && !counted[k]) continue;
      double diff = tr.models[i].eps[k] - tr.epsRealSigned[k];
      sc.peakDiff = std::max(sc.peakDiff, std::fabs(diff));
      sc.iseDiff += diff * diff;
    }
    m.estimators.push_back(sc);
  }

  m.samples = N;
  m.contour = errorStats(tr.epsReal, mask);
  m.feedSamples = mask ? static_cast<std::size_t>(std::count(counted.begin(), counted.end(), 1)) : N;
  for (int a = 0; a < naxes; ++a) {
    m.tracking[a] = errorStats(tr.err[a], mask);
    ErrorStats ue = errorStats(tr.u[a]);
    m.effortRms[a] = ue.rms;
    m.effortPeak[a] = ue.peak;
  }
  PassMetrics pm;
  pm.pass = 1;
  pm.contour = m.contour;
  m.iterations.push_back(pm);
  m.pathLength = path.length();
  m.duration = d.t.back() - d.t.front();
  for (std::size_t k = 1; k < N; ++k) {
    double ds = s[k] - s[k - 1];
    m.maxChordError = std::max(m.maxChordError, std::max(kappa[k], kappa[k - 1]) * ds * ds / 8.0);
  }
  return an;
}

Json analysisMetricsJson(const Analysis& a, const LoadedCapture& c) {
  Json j = io::metricsJson(a.scenario, a.result.metrics);
  j["source"] = "capture";
  Json w = Json::array();
  for (const auto& x : c.data.warnings) {
    std::string s = x.loc.file;
    if (x.loc.line > 0) s += ":" + std::to_string(x.loc.line);
    w.push_back(s + ": " + x.message);
  }
  j["capture"] = Json{{"file", c.spec.file},
                      {"has_drive_input", c.data.hasU},
                      {"sampling_time_s", c.data.nominalT},
                      {"commanded_path", c.curve ? "path" : (c.spline ? "spline" : "polyline")},
                      {"warnings", w}};
  return j;
}

}  // namespace cl::capture
