// Descriptions of the scenario "path" types and their keys (SPEC section 9).
#include <limits>

#include "geometry/path_json.h"
#include "geometry/path_types.h"

namespace cl::geo {

namespace detail {

namespace {

constexpr double kInfD = std::numeric_limits<double>::infinity();

ParamDesc pointKey(std::string key, std::string label, std::string doc) {
  return ParamDesc::text(std::move(key), std::move(label), "", std::move(doc) + " [x, y] or [x, y, z] in mm.").arr();
}
ParamDesc pointsKey(std::string doc) {
  return ParamDesc::text("points", "Points", "", std::move(doc) + " Array of [x, y] or [x, y, z] in mm.").arr();
}
ParamDesc radiusKey(std::string key, std::string label, double def) {
  return ParamDesc::real(std::move(key), std::move(label), "mm", def, 0.0, kInfD, "Radius of the circle.")
      .exclusiveMin();
}
ParamDesc angleKey(std::string key, std::string label, double def, std::string doc) {
  return ParamDesc::real(std::move(key), std::move(label), "deg", def, -kInfD, kInfD, std::move(doc));
}
ParamDesc degreeKey() {
  return ParamDesc::integer("degree", "Degree", 3, 1, 10, "Polynomial degree of every span (1 = polyline, 3 = cubic).");
}
ParamDesc knotsKey() {
  ParamDesc d = ParamDesc::text("knots", "Knots", "",
                                "Non-decreasing knot vector of points + degree + 1 values; absent = clamped "
                                "uniform knots on [0, 1]. The curve parameter runs over [knots[degree], "
                                "knots[points]].")
                    .arr();
  d.optional = true;
  return d;
}

std::vector<PathType> makeTable() {
  std::vector<PathType> t;
  auto add = [&](std::string type, std::string label, std::string doc, std::vector<ParamDesc> params,
                 std::vector<std::string> required, bool file = false) {
    PathType p;
    p.desc.family = "path";
    p.desc.type = std::move(type);
    p.desc.label = std::move(label);
    p.desc.doc = std::move(doc);
    p.desc.params = std::move(params);
    // Docs and the GUI see required keys only through their description.
    for (ParamDesc& d : p.desc.params)
      for (const std::string& r : required)
        if (d.key == r) d.doc += " Required.";
    p.required = std::move(required);
    p.fromFile = file;
    t.push_back(std::move(p));
  };
  add("line", "Line", "Straight line; u runs from 0 at `from` to 1 at `to`.",
      {pointKey("from", "From", "Start point."), pointKey("to", "To", "End point (different from `from`).")},
      {"from", "to"});
  add("circle", "Circle",
      "Full circle in the XY plane, run `turns` times from `start_deg`; u is the angle travelled (rad).",
      {pointKey("center", "Center", "Centre; its z is the height of the plane."), radiusKey("radius", "Radius", 10),
       angleKey("start_deg", "Start angle", 0, "Angle of the start point from +X, counter-clockwise."),
       ParamDesc::boolean("ccw", "Counter-clockwise", true, "Direction of travel seen from +Z."),
       ParamDesc::real("turns", "Turns", "", 1, 0, kInfD, "Number of revolutions (may be fractional).")
           .exclusiveMin()},
      {"center", "radius"});
  add("arc", "Arc",
      "Circular arc in the XY plane from `start_deg` to `end_deg` in the direction `ccw`; u is the angle "
      "travelled (rad). end_deg = start_deg + 360 gives a full circle.",
      {pointKey("center", "Center", "Centre; its z is the height of the plane."), radiusKey("radius", "Radius", 10),
       angleKey("start_deg", "Start angle", 0, "Angle of the start point from +X, counter-clockwise."),
       angleKey("end_deg", "End angle", 90, "Angle of the end point from +X (different from start_deg)."),
       ParamDesc::boolean("ccw", "Counter-clockwise", true, "Direction of travel seen from +Z.")},
      {"center", "radius", "start_deg", "end_deg"});
  add("circular_test", "Circular test",
      "Ballbar test (docs/ballbar.md): the circle once per direction, each with lead-in and lead-out arcs of "
      "`lead_deg` so that 360 deg of data are at full feed. Run as one path, the directions follow each other "
      "(the joint is a reversal); `contourlab-cli ballbar` runs each direction on its own and analyses both.",
      {pointKey("center", "Center", "Centre of the circle."), radiusKey("radius", "Radius", 50),
       [] {
         ParamDesc d = ParamDesc::text("directions", "Directions", "",
                                       "Array of \"ccw\" and \"cw\", in run order (default [\"ccw\", \"cw\"]).")
                           .arr();
         d.defText = "[\"ccw\", \"cw\"]";
         return d;
       }(),
       ParamDesc::real("lead_deg", "Lead arc", "deg", 10, 0, 360, "Arc run before and after the 360 deg of data."),
       angleKey("start_deg", "Start angle", 0, "Angle where the data arc starts, from the plane's first axis."),
       ParamDesc::choice("plane", "Plane", {"XY", "YZ", "ZX"}, "XY",
                         "Test plane; angles run from its first axis towards its second (YZ and ZX need a z "
                         "axis).")},
      {"center", "radius"});
  add("parabola", "Parabola",
      "y = a (x - h)^2 + k for x from `x_from` to `x_to` (seed 002 eq 5: a = 1/15, h = 15, k = -15); u = x "
      "when x_from < x_to, u = -x otherwise, so u grows along travel.",
      {ParamDesc::real("a", "a", "1/mm", 1.0 / 15.0, -kInfD, kInfD, "Curvature coefficient (y'' = 2a)."),
       ParamDesc::real("h", "h", "mm", 0, -kInfD, kInfD, "x of the vertex."),
       ParamDesc::real("k", "k", "mm", 0, -kInfD, kInfD, "y of the vertex."),
       ParamDesc::real("x_from", "x from", "mm", 0, -kInfD, kInfD, "x at the start."),
       ParamDesc::real("x_to", "x to", "mm", 30, -kInfD, kInfD, "x at the end (different from x_from).")},
      {"a", "x_from", "x_to"});
  add("involute", "Involute",
      "Involute of a circle, p = c + r (cos t + t sin t, sin t - t cos t) turned by `rotation_deg`, roll "
      "angle t from `from_deg` to `to_deg`; u = t (u = -t when unwinding inwards, from_deg > to_deg).",
      {radiusKey("base_radius", "Base radius", 5),
       ParamDesc::real("from_deg", "From", "deg", 0, 0, kInfD, "Roll angle at the start."),
       ParamDesc::real("to_deg", "To", "deg", 720, 0, kInfD, "Roll angle at the end."),
       [] {
         ParamDesc d = pointKey("center", "Center", "Centre of the base circle (default [0, 0]).");
         d.defText = "[0, 0]";
         return d;
       }(),
       angleKey("rotation_deg", "Rotation", 0, "Counter-clockwise turn of the whole involute about its centre.")},
      {"base_radius", "to_deg"});
  add("bezier", "Bezier", "Bezier curve of any degree (points - 1, up to 63), 2-D or 3-D; u in [0, 1].",
      {pointsKey("Control points, at least 2.")}, {"points"});
  add("bspline", "B-spline", "Non-rational B-spline; u runs over the knot domain.",
      {degreeKey(), pointsKey("Control points, at least degree + 1."), knotsKey()}, {"points"});
  add("nurbs", "NURBS",
      "Rational B-spline; with degree 2, weights 1, sqrt(2)/2, ... it is an exact circle. u runs over the knot "
      "domain.",
      {degreeKey(), pointsKey("Control points, at least degree + 1."),
       ParamDesc::text("weights", "Weights", "", "One weight > 0 per control point.").arr(), knotsKey()},
      {"points", "weights"});
  add("helix", "Helix",
      "Helix about a vertical axis, rising `pitch` mm per turn from the centre's height; u is the angle "
      "travelled (rad).",
      {pointKey("center", "Center", "Centre at the start height."), radiusKey("radius", "Radius", 10),
       ParamDesc::real("pitch", "Pitch", "mm", 1, -kInfD, kInfD, "Rise per turn along +Z (negative: descends)."),
       ParamDesc::real("turns", "Turns", "", 3, 0, kInfD, "Number of revolutions.").exclusiveMin(),
       ParamDesc::boolean("ccw", "Counter-clockwise", true, "Direction of travel seen from +Z."),
       angleKey("start_deg", "Start angle", 0, "Angle of the start point from +X.")},
      {"center", "radius", "pitch", "turns"});
  add("polyline", "Polyline", "Straight segments with sharp corners; u in [0, N], segment i is [i, i + 1].",
      {pointsKey("At least 2 points, no point equal to the one before.")}, {"points"});
  add("composite", "Composite",
      "Path objects joined end to start; piece i covers u in [i, i + 1] mapped onto its own domain.",
      {ParamDesc::text("segments", "Segments", "", "Array of path objects (any type, files too).").arr(),
       ParamDesc::real("gap_tolerance_mm", "Gap tolerance", "mm", 1e-6, 0, kInfD,
                       "Largest allowed distance between the end of a piece and the start of the next.")},
      {"segments"});
  add("gcode", "G-code", "RS-274/NGC program read by the G-code reader; give `file` or `text`.",
      {ParamDesc::text("file", "File", "", "Program file, relative to the scenario's folder."),
       ParamDesc::text("text", "Text", "", "The program itself.")},
      {}, true);
  add("dxf", "DXF", "Lines, arcs, polylines and splines of a DXF drawing.",
      {ParamDesc::text("file", "File", "", "DXF file, relative to the scenario's folder."),
       ParamDesc::text("layer", "Layer", "", "Only entities of this layer (default: all).")},
      {"file"}, true);
  add("csv", "CSV", "Points x, y[, z] per row, joined by straight segments.",
      {ParamDesc::text("file", "File", "", "CSV file, relative to the scenario's folder.")}, {"file"}, true);
  return t;
}

}  // namespace

const std::vector<PathType>& pathTypes() {
  static const std::vector<PathType> table = makeTable();
  return table;
}

const PathType* findPathType(std::string_view type) {
  for (const PathType& p : pathTypes())
    if (p.desc.type == type) return &p;
  return nullptr;
}

}  // namespace detail

std::vector<const ModelDesc*> pathDescs() {
  std::vector<const ModelDesc*> out;
  for (const detail::PathType& p : detail::pathTypes()) out.push_back(&p.desc);
  return out;
}

}  // namespace cl::geo
