// Scenario "path" object -> Curve. JSON shape (keys, types, ranges) is checked
// here against the type table; geometric validity is checked by the factories,
// whose GeometryError (key, index) is turned into an error at that key or item.
#include "geometry/path_json.h"

#include <cmath>

#include "geometry/curves.h"
#include "geometry/numeric.h"
#include "geometry/path_types.h"

namespace cl::geo {

namespace {

using detail::kPi;
using detail::num;
using detail::PathType;

constexpr double kDeg = kPi / 180.0;
constexpr double kMaxCoordinateMm = 1e9;

class Reader {
 public:
  Reader(const JsonNode& node, const PathType& type) : node_(node), type_(type) {}

  bool has(const std::string& key) const { return node_.has(key); }
  JsonNode at(const std::string& key) const { return node_.at(key); }

  double real(const std::string& key) const {
    const ParamDesc& d = desc(key);
    if (!node_.has(key)) {
      missing(key);
      return d.def;
    }
    JsonNode v = node_.at(key);
    double x = d.kind == ParamKind::Integer ? static_cast<double>(v.integer()) : v.number();
    if (!d.inRange(x))
      v.fail(v.name() + " = " + num(x) + " is out of range: needs " + d.rangeText() +
             (d.unit.empty() ? "" : " (" + d.unit + ")"));
    return x;
  }
  bool boolean(const std::string& key) const {
    const ParamDesc& d = desc(key);
    if (!node_.has(key)) {
      missing(key);
      return d.def != 0.0;
    }
    return node_.at(key).boolean();
  }
  Vec3 point(const std::string& key, const Vec3& def = Vec3::Zero()) const {
    if (!node_.has(key)) {
      missing(key);
      return def;
    }
    return toPoint(node_.at(key));
  }
  std::vector<Vec3> points(const std::string& key) const {
    missing(key);
    JsonNode v = node_.at(key);
    if (!v.isArray()) v.fail(v.name() + " must be an array of points [x, y] or [x, y, z]");
    std::vector<Vec3> out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(toPoint(v.at(i)));
    return out;
  }
  std::vector<double> numbers(const std::string& key) const {
    if (!node_.has(key)) {
      missing(key);
      return {};
    }
    return node_.at(key).numbers();
  }

  // Coordinates are limited to +-1e9 mm (1000 km): beyond that, squared distances
  // and lengths overflow or lose every digit (a line to [1e308, 0] once reached the
  // speed profile as "bad piece"), and no machine has such a table.
  static Vec3 toPoint(const JsonNode& v) {
    if (!v.isArray() || v.size() < 2 || v.size() > 3) v.fail(v.name() + " must be a point [x, y] or [x, y, z]");
    Vec3 p;
    for (std::size_t k = 0; k < 3; ++k) {
      if (k == 2 && v.size() == 2) {
        p[2] = 0.0;
        break;
      }
      JsonNode c = v.at(k);
      double x = c.number();
      if (std::fabs(x) > kMaxCoordinateMm)
        c.fail(c.name() + " = " + num(x) + " mm is beyond the reach of a path: coordinates are limited to +-1e+09 mm");
      p[static_cast<Eigen::Index>(k)] = x;
    }
    return p;
  }

 private:
  const ParamDesc& desc(const std::string& key) const {
    const ParamDesc* d = type_.desc.find(key);
    if (!d) throw std::logic_error("path key '" + key + "' is not described");
    return *d;
  }
  // Fails with "missing key" if the key is required and absent.
  void missing(const std::string& key) const {
    for (const std::string& r : type_.required)
      if (r == key && !node_.has(key)) (void)node_.at(key);  // throws "missing key ..."
  }

  const JsonNode& node_;
  const PathType& type_;
};

// Sweep of an arc from start to end in the direction of travel, in (0, 360] deg.
double arcSweepDeg(double startDeg, double endDeg, bool ccw) {
  double d = std::fmod(ccw ? endDeg - startDeg : startDeg - endDeg, 360.0);
  if (d <= 0.0) d += 360.0;
  return ccw ? d : -d;
}

std::unique_ptr<Curve> build(const JsonNode& node, const std::string& type, const PathType& pt) {
  Reader r(node, pt);
  if (type == "line") return makeLine(r.point("from"), r.point("to"));
  if (type == "circle" || type == "arc" || type == "helix") {
    ArcSpec s;
    s.center = r.point("center");
    s.radius = r.real("radius");
    s.start = r.real("start_deg") * kDeg;
    bool ccw = r.boolean("ccw");
    if (type == "arc") {
      double a = r.real("start_deg"), b = r.real("end_deg");
      if (a == b) r.at("end_deg").fail(node.name() + ".end_deg equals start_deg: an arc needs a nonzero sweep");
      s.sweep = arcSweepDeg(a, b, ccw) * kDeg;
    } else {
      double turns = r.real("turns");
      s.sweep = (ccw ? 1.0 : -1.0) * 2.0 * kPi * turns;
      if (type == "helix") s.rise = r.real("pitch") * turns;
    }
    return makeArc(s);
  }
  if (type == "circular_test") {
    // One arc per direction; each ends where the next starts (start +- lead).
    ArcSpec s;
    s.center = r.point("center");
    s.radius = r.real("radius");
    const double lead = r.real("lead_deg") * kDeg, start = r.real("start_deg") * kDeg;
    const std::string plane = r.has("plane") ? r.at("plane").string() : "XY";
    if (plane == "YZ") {
      s.e1 = Vec3::UnitY();
      s.e2 = Vec3::UnitZ();
    } else if (plane == "ZX") {
      s.e1 = Vec3::UnitZ();
      s.e2 = Vec3::UnitX();
    } else if (plane != "XY") { r.at("plane").fail(node.name() + ".plane must be \"XY\", \"YZ\" or \"ZX\"");
    }
    std::vector<double> signs = {1.0, -1.0};
    if (r.has("directions")) {
      JsonNode dirs = r.at("directions");
      if (!dirs.isArray() || dirs.size() == 0 || dirs.size() > 2)
        dirs.fail(node.name() + ".directions must be [\"ccw\"], [\"cw\"] or both");
      signs.clear();
      for (std::size_t i = 0; i < dirs.size(); ++i) {
        const std::string d = dirs.at(i).string();
        if (d != "ccw" && d != "cw") dirs.at(i).fail(dirs.at(i).name() + " = \"" + d + "\" is not \"ccw\" or \"cw\"");
        signs.push_back(d == "ccw" ? 1.0 : -1.0);
      }
      if (signs.size() == 2 && signs[0] == signs[1]) dirs.at(1).fail(node.name() + ".directions lists a direction twice");
    }
    std::vector<std::unique_ptr<Curve>> pieces;
    for (double sign : signs) {
      s.start = start - sign * lead;
      s.sweep = sign * (2 * kPi + 2 * lead);
      pieces.push_back(makeArc(s));
    }
    if (pieces.size() == 1) return std::move(pieces.front());
    return makeComposite(std::move(pieces), {}, 1e-9 * (1 + s.radius));
  }
  if (type == "parabola") {
    double a = r.real("a"), h = r.real("h"), k = r.real("k"), x0 = r.real("x_from"), x1 = r.real("x_to");
    if (x0 == x1) r.at("x_to").fail(node.name() + ".x_to equals x_from: the parabola needs an x range");
    return makeParabola(a, h, k, x0, x1);
  }
  if (type == "involute") {
    double from = r.real("from_deg"), to = r.real("to_deg");
    if (from == to) r.at("to_deg").fail(node.name() + ".to_deg equals from_deg: the involute needs a range");
    return makeInvolute(r.point("center"), r.real("base_radius"), from * kDeg, to * kDeg,
                        r.real("rotation_deg") * kDeg);
  }
  if (type == "bezier") return makeBezier(r.points("points"));
  if (type == "bspline") return makeBSpline(static_cast<int>(r.real("degree")), r.points("points"), r.numbers("knots"));
  if (type == "nurbs")
    return makeNurbs(static_cast<int>(r.real("degree")), r.points("points"), r.numbers("weights"),
                     r.numbers("knots"));
  if (type == "polyline") return makePolyline(r.points("points"));
  throw std::logic_error("path type '" + type + "' has no builder");
}

// Where a factory's GeometryError points in the JSON: its key (spelled as the
// scenario spells it) and item.
JsonNode errorNode(const JsonNode& node, const std::string& type, const GeometryError& e) {
  std::string key = e.key();
  if (type == "involute" && (key == "from" || key == "to")) key += "_deg";
  if (key == "rotation") key = "rotation_deg";
  if (key == "sweep") key = type == "arc" ? "end_deg" : "turns";
  if (key == "start") key = "start_deg";
  if (key == "rise") key = "pitch";
  if (key.empty() || !node.has(key)) return node;
  JsonNode v = node.at(key);
  if (e.index() >= 0 && v.isArray() && static_cast<std::size_t>(e.index()) < v.size())
    return v.at(static_cast<std::size_t>(e.index()));
  return v;
}

}  // namespace

std::unique_ptr<Curve> buildPath(const JsonNode& path, const std::string& baseDir, const PathFileImporter& importer) {
  path.requireObject();
  JsonNode typeNode = path.at("type");
  std::string type = typeNode.string();
  const PathType* pt = detail::findPathType(type);
  if (!pt) {
    std::string list;
    const auto& all = detail::pathTypes();
    for (std::size_t i = 0; i < all.size(); ++i)
      list += (i ? (i + 1 == all.size() ? " or " : ", ") : "") + all[i].desc.type;
    typeNode.fail(typeNode.name() + " = \"" + type + "\" is not one of " + list);
  }
  if (pt->fromFile) {
    if (!importer) typeNode.fail("path type '" + type + "' needs the file readers");
    return importer(path, type, baseDir);
  }
  std::vector<std::string_view> allowed{"type"};
  for (const ParamDesc& d : pt->desc.params) allowed.push_back(d.key);
  path.allowOnly(allowed);

  if (type == "composite") {
    Reader r(path, *pt);
    double gapTol = r.real("gap_tolerance_mm");
    JsonNode segs = path.at("segments");
    if (!segs.isArray() || segs.size() == 0) segs.fail(segs.name() + " must be a non-empty array of path objects");
    std::vector<std::unique_ptr<Curve>> pieces;
    pieces.reserve(segs.size());
    for (std::size_t i = 0; i < segs.size(); ++i) pieces.push_back(buildPath(segs.at(i), baseDir, importer));
    try {
      return makeComposite(std::move(pieces), {}, gapTol);
    } catch (const GeometryError& e) {
      JsonNode at = errorNode(path, type, e);
      throw InputError(at.loc(), path.name() + "." + e.what());
    }
  }
  try {
    return build(path, type, *pt);
  } catch (const GeometryError& e) {
    JsonNode at = errorNode(path, type, e);
    std::string msg = e.what();
    bool namesKey = !e.key().empty() && msg.rfind(e.key(), 0) == 0;
    throw InputError(at.loc(), path.name() + (namesKey ? "." : ": ") + msg);
  }
}

}  // namespace cl::geo
