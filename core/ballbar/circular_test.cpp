#include "ballbar/circular_test.h"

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

std::string dirName(int d) { return d > 0 ? "ccw" : "cw"; }

}  // namespace

CircularTestSpec circularTestSpec(const Scenario& s, const JsonNode* located) {
  const Json& path = s.path;
  const std::string type = path.is_object() ? path.value("type", std::string()) : std::string();
  CircularTestSpec spec;
  if (type == "circular_test") {
    spec.center = point(path["center"]);
    spec.radius = number(path, type, "radius");
    spec.leadDeg = number(path, type, "lead_deg");
    spec.startDeg = number(path, type, "start_deg");
    spec.plane = path.value("plane", std::string("XY"));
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
  r.feed = s.feed.get("rate_mm_s");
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

void analyseCircularTest(CircularTestResult& r) {
  const CircularTestSpec& spec = r.spec;
  const double lead = spec.ownPath ? 0.0 : spec.leadDeg * kDeg;
  const int a0 = spec.axis[0], a1 = spec.axis[1];
  std::vector<BallbarRunInput> in;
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
  for (const Diagnosis* d : rep.ranked()) {
    // Printed to the resolution that means something in each unit (0.01 um, 1 us,
    // 0.1 ppm or um/m, 1 um of period), so that noise-level digits do not show.
    const double res = d->unit == "um" ? 0.01 : d->unit == "ms" ? 0.001 : d->unit == "mm" ? 0.001 : 0.1;
    const double rounded = std::round(d->value / res) * res;
    std::string v = rounded == 0 ? "0" : formatSignificant(rounded, 4);
    if (rep.fit.poor) v += " (?)";
    std::string share = "-";
    if (d->pvUm > 0) share = d->shareOfG < 0.001 ? "< 0.1 %" : formatSignificant(100 * d->shareOfG, 3) + " %";
    os << "| " << d->label << " | " << v << " | " << d->unit << " | " << share << " |\n";
  }
  return os.str();
}

}  // namespace cl::analysis
