// buildPath: every SPEC section 9 path type from JSON, and every bad input with
// its exact message and place.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/curves.h"
#include "geometry/path_json.h"
#include "util/json_doc.h"

namespace cl::geo {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::unique_ptr<Curve> build(const std::string& text, const PathFileImporter& imp = {}) {
  auto doc = JsonDoc::parse(text, "s.json");
  return buildPath(doc->root().at("path"), "/base", imp);
}

std::string errorOf(const std::string& text, const PathFileImporter& imp = {}) {
  try {
    build(text, imp);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "no error";
}

TEST(BuildPath, EveryAnalyticType) {
  auto line = build(R"({"path": {"type": "line", "from": [0, 0], "to": [3, 4]}})");
  EXPECT_EQ(line->kind(), "line");
  EXPECT_DOUBLE_EQ(line->length(), 5.0);

  auto circle = build(R"({"path": {"type": "circle", "center": [1, 2, 3], "radius": 2, "start_deg": 90,
                                    "ccw": false, "turns": 1.5}})");
  EXPECT_NEAR(circle->length(), 1.5 * 2 * kPi * 2, 1e-12);
  EXPECT_NEAR((circle->start() - Vec3(1, 4, 3)).norm(), 0, 1e-15);
  EXPECT_NEAR((circle->point(kPi / 2) - Vec3(3, 2, 3)).norm(), 0, 1e-14);  // clockwise from the top
  EXPECT_EQ(circle->dim(), 3);

  auto arc = build(R"({"path": {"type": "arc", "center": [0, 0], "radius": 5, "start_deg": 350, "end_deg": 10}})");
  EXPECT_NEAR(arc->u1(), 20 * kPi / 180, 1e-14);  // ccw through 0 deg
  auto arcCw = build(R"({"path": {"type": "arc", "center": [0, 0], "radius": 5, "start_deg": 350,
                                   "end_deg": 10, "ccw": false}})");
  EXPECT_NEAR(arcCw->u1(), 340 * kPi / 180, 1e-14);
  EXPECT_NEAR((arcCw->end() - Vec3(5 * std::cos(kPi / 18), 5 * std::sin(kPi / 18), 0)).norm(), 0, 1e-14);

  auto par = build(R"({"path": {"type": "parabola", "a": 0.0666666666666666667, "h": 15, "k": -15,
                                "x_from": 0, "x_to": 30}})");
  EXPECT_NEAR((par->start() - Vec3(0, 0, 0)).norm(), 0, 1e-13);
  EXPECT_NEAR(par->point(15).y(), -15, 1e-15);

  auto inv = build(R"({"path": {"type": "involute", "base_radius": 2, "to_deg": 360, "center": [1, 1],
                                "rotation_deg": 90}})");
  EXPECT_NEAR(inv->length(), 2 * (2 * kPi) * (2 * kPi) / 2, 1e-12);
  EXPECT_NEAR((inv->start() - Vec3(1, 3, 0)).norm(), 0, 1e-15);  // base circle point turned by 90 deg

  auto helix = build(R"({"path": {"type": "helix", "center": [0, 0, -1], "radius": 3, "pitch": 2, "turns": 4}})");
  EXPECT_NEAR((helix->end() - Vec3(3, 0, 7)).norm(), 0, 1e-12);
  EXPECT_EQ(helix->kind(), "helix");
}

TEST(BuildPath, EverySplineAndPieceType) {
  auto bez = build(R"({"path": {"type": "bezier", "points": [[0, 0], [50, -200], [150, 200], [0, 0]]}})");
  EXPECT_TRUE(bez->closed());
  EXPECT_EQ(bez->kind(), "bezier");

  auto bs = build(R"({"path": {"type": "bspline", "degree": 2, "points": [[0, 0], [1, 1], [2, 0], [3, 1]]}})");
  EXPECT_EQ(bs->kind(), "bspline");
  EXPECT_EQ(bs->end(), Vec3(3, 1, 0));

  auto nu = build(R"({"path": {"type": "nurbs", "degree": 2,
      "points": [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]],
      "weights": [1, 0.70710678118654752, 1, 0.70710678118654752, 1, 0.70710678118654752, 1,
                  0.70710678118654752, 1],
      "knots": [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]}})");
  EXPECT_NEAR(nu->length(), 2 * kPi, 1e-12);
  EXPECT_NEAR(nu->nearest(Vec3(3, 0, 0)).distance, 2.0, 1e-12);

  auto poly = build(R"({"path": {"type": "polyline", "points": [[0, 0], [3, 0], [3, 4, 1]]}})");
  EXPECT_NEAR(poly->length(), 3 + std::sqrt(17.0), 1e-14);
  EXPECT_EQ(poly->dim(), 3);

  auto comp = build(R"({"path": {"type": "composite", "segments": [
      {"type": "line", "from": [0, 0], "to": [10, 0]},
      {"type": "arc", "center": [10, 5], "radius": 5, "start_deg": -90, "end_deg": 90},
      {"type": "polyline", "points": [[10, 10], [0, 10], [0, 0.0000001]]}]}})");
  EXPECT_NEAR(comp->length(), 10 + 5 * kPi + 10 + 9.9999999, 1e-12);
  EXPECT_EQ(comp->u1(), 3.0);
  EXPECT_EQ(comp->kind(), "composite");
}

TEST(BuildPath, FileTypesGoToTheImporter) {
  std::string seenType, seenDir;
  PathFileImporter imp = [&](const JsonNode& node, std::string_view type, const std::string& dir) {
    seenType = type;
    seenDir = dir;
    EXPECT_EQ(node.at("file").string(), "part.ngc");
    return std::unique_ptr<Curve>(makeLine({0, 0, 0}, {1, 0, 0}));
  };
  auto c = build(R"({"path": {"type": "gcode", "file": "part.ngc"}})", imp);
  EXPECT_EQ(seenType, "gcode");
  EXPECT_EQ(seenDir, "/base");
  EXPECT_EQ(c->length(), 1.0);
  // Inside a composite too.
  auto comp = build(R"({"path": {"type": "composite", "segments": [{"type": "gcode", "file": "part.ngc"},
                        {"type": "line", "from": [1, 0], "to": [1, 1]}]}})",
                    imp);
  EXPECT_EQ(comp->length(), 2.0);
}

TEST(BuildPathErrors, KeysAndTypes) {
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"circle\",\n  \"center\": [0, 0],\n  \"radius\": 5,\n  \"colour\": 1}}"),
            "error: s.json:5:3: unknown key 'colour' in path (allowed: type center radius start_deg ccw turns)");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"circle\",\n  \"center\": [0, 0],\n  \"radius\": \"5\"}}"),
            "error: s.json:4:13: path.radius must be a number, not a string");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"circle\",\n  \"center\": [0, 0]}}"),
            "error: s.json:1:10: missing key 'radius' in path");
  EXPECT_EQ(errorOf("{\"path\": {\"radius\": 1}}"), "error: s.json:1:10: missing key 'type' in path");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"spiral\"}}"),
            "error: s.json:2:11: path.type = \"spiral\" is not one of line, circle, arc, circular_test, parabola, involute, "
            "bezier, bspline, nurbs, helix, polyline, composite, gcode, dxf or csv");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"dxf\", \"file\": \"a.dxf\"}}"),
            "error: s.json:2:11: path type 'dxf' needs the file readers");
  EXPECT_EQ(errorOf("{\"path\": [1, 2]}"), "error: s.json:1:10: path must be an object, not an array");
}

TEST(BuildPathErrors, PointsAndNumbers) {
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"line\",\n  \"from\": [1],\n  \"to\": [2, 2]}}"),
            "error: s.json:3:11: path.from must be a point [x, y] or [x, y, z]");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"line\",\n  \"from\": [1, \"a\"],\n  \"to\": [2, 2]}}"),
            "error: s.json:3:15: path.from[1] must be a number, not a string");
  // JSON text cannot hold NaN; documents built in memory can.
  Json j = Json::parse(R"({"path": {"type": "circle", "center": [0, 0], "radius": 1}})");
  j["path"]["radius"] = std::nan("");
  auto doc = JsonDoc::fromJson(j, "mem.json");
  try {
    buildPath(doc->root().at("path"), "");
    ADD_FAILURE() << "NaN radius accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "error: mem.json: path.radius must be finite");
  }
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"polyline\",\n  \"points\": {\"x\": 1}}}"),
            "error: s.json:3:13: path.points must be an array of points [x, y] or [x, y, z]");
}

TEST(BuildPathErrors, DegenerateGeometry) {
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"line\",\n  \"from\": [1, 2],\n  \"to\": [1, 2]}}"),
            "error: s.json:4:9: path.to equals from: a line needs two different points");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"circle\",\n  \"center\": [0, 0],\n  \"radius\": 0}}"),
            "error: s.json:4:13: path.radius = 0 is out of range: needs 0 < value (mm)");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"arc\",\n  \"center\": [0, 0],\n  \"radius\": -2,\n"
                    "  \"start_deg\": 0, \"end_deg\": 5}}"),
            "error: s.json:4:13: path.radius = -2 is out of range: needs 0 < value (mm)");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"arc\",\n  \"center\": [0, 0],\n  \"radius\": 2,\n"
                    "  \"start_deg\": 30,\n  \"end_deg\": 30}}"),
            "error: s.json:6:14: path.end_deg equals start_deg: an arc needs a nonzero sweep");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"circle\",\n  \"center\": [0, 0],\n  \"radius\": 2,\n"
                    "  \"turns\": 0}}"),
            "error: s.json:5:12: path.turns = 0 is out of range: needs 0 < value");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"helix\",\n  \"center\": [0, 0],\n  \"radius\": 2,\n"
                    "  \"pitch\": 1,\n  \"turns\": -1}}"),
            "error: s.json:6:12: path.turns = -1 is out of range: needs 0 < value");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"parabola\",\n  \"a\": 1,\n  \"x_from\": 2,\n  \"x_to\": 2}}"),
            "error: s.json:5:11: path.x_to equals x_from: the parabola needs an x range");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"involute\",\n  \"base_radius\": 1,\n  \"from_deg\": -5,\n"
                    "  \"to_deg\": 90}}"),
            "error: s.json:4:15: path.from_deg = -5 is out of range: needs 0 <= value (deg)");
}

TEST(BuildPathErrors, SplineInputs) {
  const std::string head = "{\"path\": {\n  \"type\": \"bspline\",\n  \"degree\": 3,\n";
  const std::string pts5 = "  \"points\": [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]],\n";
  EXPECT_EQ(errorOf(head + pts5 + "  \"knots\": [0, 0, 0, 0.5, 0.2, 1, 1, 1, 1]}}"),
            "error: s.json:5:27: path.knots must be non-decreasing: knots[4] = 0.2 is less than knots[3] = 0.5");
  EXPECT_EQ(errorOf(head + pts5 + "  \"knots\": [0, 0, 0, 1, 1, 1, 1]}}"),
            "error: s.json:5:12: path.knots has 7 values; degree 3 with 5 points needs 9");
  EXPECT_EQ(errorOf(head + "  \"points\": [[0, 0], [1, 1], [2, 0]]}}"),
            "error: s.json:4:13: path.points: degree 3 needs at least 4 points (got 3)");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"bspline\",\n  \"degree\": 11,\n" + pts5 + "  \"knots\": []}}"),
            "error: s.json:3:13: path.degree = 11 is out of range: needs 1 <= value <= 10");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"bspline\",\n  \"degree\": 2.5,\n" + pts5 + "  \"knots\": []}}"),
            "error: s.json:3:13: path.degree must be a whole number, not a fraction");
  // A clamped end may repeat p + 1 times; inside the domain at most p times.
  EXPECT_EQ(errorOf(head + pts5 + "  \"knots\": [0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1]}}"), "no error");
  EXPECT_EQ(errorOf(head + "  \"points\": [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0], [5, 1], [6, 0], [7, 1]],\n" +
                    "  \"knots\": [0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1]}}"),
            "error: s.json:5:25: path.knots[4] = 0.5 is repeated 4 times; degree 3 allows at most 3 inside the domain");
  const std::string nurbs = "{\"path\": {\n  \"type\": \"nurbs\",\n  \"degree\": 2,\n"
                            "  \"points\": [[0, 0], [1, 1], [2, 0]],\n";
  EXPECT_EQ(errorOf(nurbs + "  \"weights\": [1, 2, 0]}}"),
            "error: s.json:5:21: path.weights[2] = 0 must be > 0");
  EXPECT_EQ(errorOf(nurbs + "  \"weights\": [1, -0.5, 1]}}"),
            "error: s.json:5:18: path.weights[1] = -0.5 must be > 0");
  EXPECT_EQ(errorOf(nurbs + "  \"weights\": [1, 1]}}"),
            "error: s.json:5:14: path.weights has 2 values; it needs one per point (3)");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"bezier\",\n  \"points\": [[1, 1]]}}"),
            "error: s.json:3:13: path.points: a Bezier curve needs at least 2 points (got 1)");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"bezier\",\n  \"points\": [[1, 1], [1, 1]]}}"),
            "error: s.json:3:13: path.points all coincide: the curve has zero length");
}

// A line ending at [1e308, 0] reached the speed profile as "feed: speed profile:
// bad piece" (its length overflowed there); now the coordinate itself is refused.
TEST(BuildPathErrors, CoordinatesBeyondReachAreLocated) {
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"line\", \"from\": [0, 0],\n  \"to\": [1e308, 0]}}"),
            "error: s.json:3:10: path.to[0] = 1e+308 mm is beyond the reach of a path: coordinates are limited to "
            "+-1e+09 mm");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"polyline\",\n  \"points\": [[0, 0], [1, -2e9, 0]]}}"),
            "error: s.json:3:26: path.points[1][1] = -2e+09 mm is beyond the reach of a path: coordinates are "
            "limited to +-1e+09 mm");
}

TEST(BuildPathErrors, PolylineAndComposite) {
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"polyline\",\n  \"points\": [[0, 0], [1, 0], [1, 0], [2, 2]]}}"),
            "error: s.json:3:30: path.points[2] repeats points[1]");
  EXPECT_EQ(errorOf("{\"path\": {\n  \"type\": \"polyline\",\n  \"points\": [[0, 0]]}}"),
            "error: s.json:3:13: path.points: a polyline needs at least 2 points (got 1)");
  EXPECT_EQ(errorOf("{\"path\": {\"type\": \"composite\", \"segments\": [\n"
                    "  {\"type\": \"line\", \"from\": [0, 0], \"to\": [1, 0]},\n"
                    "  {\"type\": \"line\", \"from\": [1.5, 0], \"to\": [2, 0]}]}}"),
            "error: s.json:3:3: path.segments[1] starts 0.5 mm away from the end of segments[0] "
            "(allowed gap 1e-06 mm)");
  EXPECT_EQ(errorOf("{\"path\": {\"type\": \"composite\", \"gap_tolerance_mm\": 0.6, \"segments\": [\n"
                    "  {\"type\": \"line\", \"from\": [0, 0], \"to\": [1, 0]},\n"
                    "  {\"type\": \"line\", \"from\": [1.5, 0], \"to\": [2, 0]}]}}"),
            "no error");
  EXPECT_EQ(errorOf("{\"path\": {\"type\": \"composite\", \"segments\": [\n"
                    "  {\"type\": \"line\", \"from\": [0, 0], \"to\": [1, 0]},\n"
                    "  {\"type\": \"circle\", \"center\": [1, 1], \"radius\": -1}]}}"),
            "error: s.json:3:50: path.segments[1].radius = -1 is out of range: needs 0 < value (mm)");
  EXPECT_EQ(errorOf("{\"path\": {\"type\": \"composite\", \"segments\": []}}"),
            "error: s.json:1:44: path.segments must be a non-empty array of path objects");
}

TEST(PathDescs, DescribeEveryTypeAndTheKeysTheReaderAccepts) {
  std::vector<const ModelDesc*> d = pathDescs();
  std::vector<std::string> types;
  for (const ModelDesc* m : d) {
    types.push_back(m->type);
    EXPECT_EQ(m->family, "path");
    EXPECT_FALSE(m->doc.empty()) << m->type;
    for (const ParamDesc& p : m->params) EXPECT_FALSE(p.doc.empty()) << m->type << "." << p.key;
  }
  EXPECT_EQ(types, (std::vector<std::string>{"line", "circle", "arc", "circular_test", "parabola", "involute", "bezier", "bspline",
                                             "nurbs", "helix", "polyline", "composite", "gcode", "dxf", "csv"}));
  const ModelDesc* nurbs = findModel(d, "nurbs");
  ASSERT_NE(nurbs, nullptr);
  ASSERT_NE(nurbs->find("weights"), nullptr);
  EXPECT_EQ(nurbs->find("weights")->kind, ParamKind::Text);
  EXPECT_NE(nurbs->find("weights")->doc.find("Required."), std::string::npos);
  EXPECT_EQ(nurbs->find("knots")->doc.find("Required."), std::string::npos);
  // Every described key is accepted by the reader (the unknown-key check uses the
  // same list): a circle with all its keys builds.
  EXPECT_NO_THROW(build(R"({"path": {"type": "circle", "center": [0, 0], "radius": 1, "start_deg": 0,
                                     "ccw": true, "turns": 2}})"));
}

}  // namespace
}  // namespace cl::geo
