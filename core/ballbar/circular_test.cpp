#include "ballbar/circular_test.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "geometry/curves.h"
#include "geometry/path_json.h"
#include "util/error.h"
#include "util/format.h"

namespace cl::analysis {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

// Defaults of the path keys come from the path type's description (core/geometry).
double keyDefault(const std::string& type, const std::string& key) {
  for (const ModelDesc* d : geo::pathDescs())
    if (d->type == type)
      if (const ParamDesc* p = d->find(key)) return p->def;
  return 0;
}

double number(const Json& path, const std::string& type, const std::string& key) {
  if (path.contains(key) && path[key].is_number()) return path[key].get<double>();
  return keyDefault(type, key);
}

geo::Vec3 point(const Json& v) {
  geo::Vec3 p = geo::Vec3::Zero();
  if (v.is_array())
    for (std::size_t i = 0; i < v.size() && i < 3; ++i) p[static_cast<int>(i)] = v[i].get<double>();
  return p;
}

[[noreturn]] void failAt(const JsonNode* located, const std::string& key, const std::string& msg) {
  if (located) {
    if (!key.empty() && located->has(key)) located->at(key).fail(msg);
    located->fail(msg);
  }
  throw InputError({}, msg);
}

// A string member or its default (the reader has checked the types already).
std::string text(const Json& j, const char* key, const char* def) {
  if (!j.is_object()) return def;
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get_ref<const std::string&>() : std::string(def);
}

std::string dirName(int d) { return d > 0 ? "ccw" : "cw"; }

}  // namespace

CircularTestSpec circularTestSpec(const Scenario& s, const JsonNode* located) {
  const Json& path = s.path;
  const std::string type = text(path, "type", "");
  CircularTestSpec spec;
  if (type == "circular_test") {
    spec.center = point(path["center"]);
    spec.radius = number(path, type, "radius");
    spec.leadDeg = number(path, type, "lead_deg");
    spec.startDeg = number(path, type, "start_deg");
    spec.plane = text(path, "plane", "XY");
    if (path.contains("directions"))
      for (const auto& d : path["directions"]) spec.directions.push_back(d.get<std::string>() == "cw" ? -1 : 1);
    else
      spec.directions = {1, -1};
  } else if (type == "circle" || type == "arc") {
    spec.ownPath = true;
    spec.center = point(path["center"]);
    spec.radius = number(path, type, "radius");
    spec.startDeg = number(path, type, "start_deg");
    const bool ccw = path.contains("ccw") ? path["ccw"].get<bool>() : keyDefault(type, "ccw") != 0;
    spec.directions = {ccw ? 1 : -1};
    double sweep = 0;
    std::string key;
    if (type == "circle") {
      sweep = 360 * number(path, type, "turns");
      key = "turns";
    } else {
      double d = std::fmod(ccw ? number(path, type, "end_deg") - spec.startDeg
                               : spec.startDeg - number(path, type, "end_deg"), 360.0);
      if (d <= 0) d += 360;
      sweep = d;
      key = "end_deg";
    }
    if (sweep < 360 - 1e-9)
      failAt(located, key,
             "ballbar: the " + type + " covers " + formatSignificant(sweep, 6) +
                 " deg; a circular test needs 360 deg in each direction (use path type circular_test)");
  } else {
    failAt(located, "type",
           "ballbar: the path is '" + type + "', not a circle: use path type circular_test (or a full circle)");
  }
  if (!(spec.radius > 0)) failAt(located, "radius", "ballbar: the radius must be > 0");
  if (spec.plane == "YZ") {
    spec.axis[0] = 1;
    spec.axis[1] = 2;
    spec.e1 = geo::Vec3::UnitY();
    spec.e2 = geo::Vec3::UnitZ();
  } else if (spec.plane == "ZX") {
    spec.axis[0] = 2;
    spec.axis[1] = 0;
    spec.e1 = geo::Vec3::UnitZ();
    spec.e2 = geo::Vec3::UnitX();
  }
  if (spec.axis[0] >= s.naxes() || spec.axis[1] >= s.naxes())
    failAt(located, "plane", "ballbar: plane " + spec.plane + " needs a z axis in 'axes'");
  return spec;
}

std::unique_ptr<geo::Curve> circularTestArc(const CircularTestSpec& spec, int direction) {
  geo::ArcSpec a;
  a.center = spec.center;
  a.e1 = spec.e1;
  a.e2 = spec.e2;
  a.radius = spec.radius;
  const double lead = spec.leadDeg * kDeg;
  a.start = spec.startDeg * kDeg - direction * lead;
  a.sweep = direction * (2 * kPi + 2 * lead);
  return geo::makeArc(a);
}

CircularTestResult runCircularTest(const Scenario& s, const CircularTestSpec& spec, const SimOptions& opt) {
  CircularTestResult r;
  r.spec = spec;
  r.feed = s.feedParams().rate;
  SimOptions o = opt;
  o.recordTrace = true;
  const std::size_t nd = spec.directions.size();
  for (std::size_t i = 0; i < nd; ++i) {
    if (opt.progress)
      o.progress = [&opt, i, nd](double f) { opt.progress((static_cast<double>(i) + f) / static_cast<double>(nd)); };
    CircularTestRun run;
    run.direction = spec.directions[i];
    if (spec.ownPath) {
      run.sim = simulate(s, o);
    } else {
      auto arc = circularTestArc(spec, run.direction);
      run.sim = simulate(s, *arc, o);
    }
    r.runs.push_back(std::move(run));
  }
  analyseCircularTest(r);
  return r;
}

namespace {

// The figures and diagnosis of runs whose data arcs are cut (runs[i].p, q).
void analyseCut(CircularTestResult& r) {
  const CircularTestSpec& spec = r.spec;
  const int a0 = spec.axis[0], a1 = spec.axis[1];
  std::vector<BallbarRunInput> in;
  for (CircularTestRun& run : r.runs) {
    BallbarRunInput b;
    b.direction = run.direction;
    b.p = run.p.data();
    b.q = run.q.data();
    b.n = run.p.size();
    in.push_back(b);
  }
  BallbarSettings st;
  st.feed = r.feed;
  const char* names[3] = {"x", "y", "z"};
  st.axes[0] = names[a0];
  st.axes[1] = names[a1];
  const Circle2 nominal{spec.center[a0], spec.center[a1], spec.radius};
  try {
    r.report = analyseBallbar(nominal, in, st);
  } catch (const std::invalid_argument& e) {
    throw InputError({}, e.what());
  }
}

}  // namespace

void analyseCircularTest(CircularTestResult& r) {
  const CircularTestSpec& spec = r.spec;
  const double lead = spec.ownPath ? 0.0 : spec.leadDeg * kDeg;
  const int a0 = spec.axis[0], a1 = spec.axis[1];
  for (CircularTestRun& run : r.runs) {
    const Trace& tr = run.sim.trace;
    run.p.clear();
    run.q.clear();
    run.p.reserve(tr.size());
    run.q.reserve(tr.size());
    // The data arc: the samples whose reference has travelled [lead, lead + 360 deg).
    for (std::size_t k = 0; k < tr.size(); ++k) {
      const double u = tr.refU[k] - lead;
      if (u < 0 || u >= 2 * kPi) continue;
      run.p.push_back(tr.pos[a0][k]);
      run.q.push_back(tr.pos[a1][k]);
    }
  }
  analyseCut(r);
}

CircularTestResult analyseRecordedCircularTest(const CircularTestSpec& spec, double feed, const Recording& rec,
                                               const std::function<SourceLoc(std::size_t)>& locate) {
  CircularTestResult r;
  r.spec = spec;
  const int a0 = spec.axis[0], a1 = spec.axis[1];
  const std::vector<double>& rp = rec.ref[a0];
  const std::vector<double>& rq = rec.ref[a1];
  const std::size_t n = rec.size();
  auto where = [&](std::size_t k) { return locate ? locate(k) : SourceLoc{}; };
  if (n < 2 || rp.size() < n || rq.size() < n) throw InputError(where(0), "ballbar: the recording is empty");
  // The commanded angle about the nominal centre, unwrapped.
  const double cx = spec.center[a0], cy = spec.center[a1];
  std::vector<double> th(n);
  for (std::size_t k = 0; k < n; ++k) {
    th[k] = std::atan2(rq[k] - cy, rp[k] - cx);
    if (k > 0) {
      double d = th[k] - std::remainder(th[k - 1], 2 * kPi);
      if (d > kPi) d -= 2 * kPi;
      if (d < -kPi) d += 2 * kPi;
      th[k] = th[k - 1] + d;
    }
  }
  // Stretches of one direction between reversals: the angle has come back more than
  // kHyst from its extreme (commanded positions that jitter at a standstill, e.g.
  // quantised by the recorder, do not count as reversals).
  constexpr double kHyst = 1e-3;
  struct Stretch {
    std::size_t from, to;
    int dir;
    double sweep;
  };
  std::vector<Stretch> stretches;
  std::size_t from = 0, ext = 0;
  int dir = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (dir == 0) {
      if (std::fabs(th[k] - th[from]) > kHyst) {
        dir = th[k] > th[from] ? 1 : -1;
        ext = k;
      }
    } else if ((th[k] - th[ext]) * dir > 0) {
      ext = k;
    } else if ((th[ext] - th[k]) * dir > kHyst) {
      stretches.push_back({from, ext, dir, std::fabs(th[ext] - th[from])});
      from = ext;
      dir = -dir;
      ext = k;
    }
  }
  if (dir != 0) stretches.push_back({from, ext, dir, std::fabs(th[ext] - th[from])});
  // The directions wanted: the spec's, else every one the recording moves in (more
  // than 10 deg), in the order they come.
  std::vector<int> wanted = spec.directions;
  if (wanted.empty())
    for (const Stretch& st : stretches)
      if (st.sweep > 10 * kDeg && std::find(wanted.begin(), wanted.end(), st.dir) == wanted.end())
        wanted.push_back(st.dir);
  if (wanted.empty()) throw InputError(where(0), "ballbar: the commanded positions do not move around the circle");
  double timeSum = 0;
  for (int d : wanted) {
    const Stretch* best = nullptr;
    for (const Stretch& st : stretches)
      if (st.dir == d && (!best || st.sweep > best->sweep)) best = &st;
    if (!best) throw InputError(where(0), "ballbar: the recording holds no " + dirName(d) + " run");
    if (best->sweep < 2 * kPi - 1e-6)
      throw InputError(where(best->from), "ballbar: the " + dirName(d) + " run covers " +
                                              formatSignificant(best->sweep / kDeg, 4) +
                                              " deg; a circular test needs 360 deg in each direction");
    // The middle 360 deg of the stretch.
    const double lo = 0.5 * (best->sweep - 2 * kPi);
    CircularTestRun run;
    run.direction = d;
    std::size_t first = n, last = 0;
    for (std::size_t k = best->from; k <= best->to; ++k) {
      const double travelled = (th[k] - th[best->from]) * d - lo;
      if (travelled < 0 || travelled >= 2 * kPi) continue;
      run.p.push_back(rec.pos[a0][k]);
      run.q.push_back(rec.pos[a1][k]);
      first = std::min(first, k);
      last = k;
    }
    // Time of the data arc: its samples times their mean spacing (n samples, n - 1 steps).
    if (rec.t && last > first)
      timeSum += ((*rec.t)[last] - (*rec.t)[first]) * static_cast<double>(run.p.size()) /
                 static_cast<double>(run.p.size() - 1);
    r.runs.push_back(std::move(run));
  }
  r.feed = feed > 0 ? feed : timeSum > 0 ? 2 * kPi * spec.radius * static_cast<double>(wanted.size()) / timeSum : 0;
  analyseCut(r);
  return r;
}

CircularTestSpec recordedCircleSpec(const Recording& rec, const SourceLoc& where) {
  const std::size_t n = rec.size();
  const auto c = fitCircle(rec.ref[0].data(), rec.ref[1].data(), n);
  if (!c) throw InputError(where, "ballbar: the commanded positions are not a circle (they lie on a line)");
  double worst = 0;
  for (std::size_t k = 0; k < n; ++k)
    worst = std::max(worst, std::fabs(std::hypot(rec.ref[0][k] - c->cx, rec.ref[1][k] - c->cy) - c->r));
  // A recorder quantises: allow 1e-4 R and 1 um beside it.
  if (worst > 1e-4 * c->r + 1e-3)
    throw InputError(where, "ballbar: the commanded positions are not a circle: they depart from their "
                            "least-squares circle (R " + formatSignificant(c->r, 6) + " mm) by up to " +
                                formatSignificant(worst, 3) + " mm; give the capture a circular_test \"path\"");
  CircularTestSpec spec;
  spec.center = geo::Vec3(c->cx, c->cy, 0);
  spec.radius = c->r;
  return spec;
}

Json ballbarJson(const CircularTestResult& r) {
  const BallbarReport& rep = r.report;
  Json j = Json::object();
  j["radius_mm"] = r.spec.radius;
  j["feed_mm_s"] = r.feed;
  j["plane"] = r.spec.plane;
  j["center_mm"] = {rep.nominal.cx, rep.nominal.cy};
  Json runs = Json::object();
  for (const BallbarRunFigures& f : rep.runs) {
    const BallbarFigures& g = f.data.fig;
    Json o = Json::object();
    o["G_um"] = g.circularDeviation * 1000;
    o["F_max_um"] = g.radialDevMax * 1000;
    o["F_min_um"] = g.radialDevMin * 1000;
    o["lsq_center_mm"] = {g.lsq.cx, g.lsq.cy};
    o["lsq_radius_mm"] = g.lsq.r;
    o["min_zone_um"] = f.minZone.width() * 1000;
    o["min_zone_center_mm"] = {f.minZone.cx, f.minZone.cy};
    o["coverage_deg"] = f.coverageDeg;
    o["samples"] = f.data.deviation.size();
    runs[dirName(f.direction)] = o;
  }
  j["runs"] = runs;
  j["G_b_um"] = rep.Gb * 1000;
  j["H_um"] = rep.H * 1000;
  j["lsq_center_mm"] = {rep.lsqBoth.cx, rep.lsqBoth.cy};
  j["lsq_radius_mm"] = rep.lsqBoth.r;
  Json diag = Json::object(), share = Json::object(), ranking = Json::array();
  for (const Diagnosis& d : rep.diagnostics) {
    diag[d.key] = d.value;
    share[d.key] = d.shareOfG;
  }
  for (const Diagnosis* d : rep.ranked())
    ranking.push_back({{"key", d->key}, {"label", d->label}, {"value", d->value}, {"unit", d->unit},
                       {"pv_um", d->pvUm}, {"share_of_G", d->shareOfG}});
  j["diagnostics"] = diag;
  j["share_of_G"] = share;
  j["ranking"] = ranking;
  j["fit"] = {{"residual_rms_um", rep.fit.residualRmsUm},
              {"residual_pv_um", rep.fit.residualPvUm},
              {"quality", rep.fit.poor ? "poor" : "good"},
              {"note", rep.fit.note}};
  return j;
}

std::string diagnosisValueText(const Diagnosis& d, bool poorFit) {
  // Printed to the resolution that means something in each unit (0.01 um, 1 us,
  // 0.1 ppm or um/m, 1 um of period), so that noise-level digits do not show.
  const double res = d.unit == "um" ? 0.01 : d.unit == "ms" ? 0.001 : d.unit == "mm" ? 0.001 : 0.1;
  const double rounded = std::round(d.value / res) * res;
  std::string v = rounded == 0 ? "0" : formatSignificant(rounded, 4);
  if (poorFit) v += " (?)";
  return v;
}

std::string diagnosisShareText(const Diagnosis& d) {
  if (!(d.pvUm > 0)) return "-";
  return d.shareOfG < 0.001 ? "< 0.1 %" : formatSignificant(100 * d.shareOfG, 3) + " %";
}

std::string directionName(int direction) { return dirName(direction); }

std::string ballbarSummary(const CircularTestResult& r) {
  const BallbarReport& rep = r.report;
  std::ostringstream os;
  auto um = [](double mm) { return formatSignificant(mm * 1000, 3); };
  os << "circular test: R " << formatSignificant(r.spec.radius, 6) << " mm, feed " << formatSignificant(r.feed, 4)
     << " mm/s, plane " << r.spec.plane << "\n";
  os << "| run | G um | F_max um | F_min um | min zone um |\n|---|---|---|---|---|\n";
  for (const BallbarRunFigures& f : rep.runs)
    os << "| " << dirName(f.direction) << " | " << um(f.data.fig.circularDeviation) << " | "
       << um(f.data.fig.radialDevMax) << " | " << um(f.data.fig.radialDevMin) << " | " << um(f.minZone.width())
       << " |\n";
  os << "G(b) " << um(rep.Gb) << " um, H " << um(rep.H) << " um\n";
  if (rep.fit.poor) os << "poor fit: " << rep.fit.note << "\n";
  os << "| diagnosis | value | unit | share of G(b) |\n|---|---|---|---|\n";
  for (const Diagnosis* d : rep.ranked())
    os << "| " << d->label << " | " << diagnosisValueText(*d, rep.fit.poor) << " | " << d->unit << " | "
       << diagnosisShareText(*d) << " |\n";
  return os.str();
}

}  // namespace cl::analysis
