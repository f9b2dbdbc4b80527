#include "gcode/dxf_reader.h"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <Eigen/Geometry>

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "gcode/dxf_check.h"
#include "gcode/spline_math.h"

namespace cl::gcode {

namespace {

constexpr double kPi = std::numbers::pi;

struct RawEntity {
  enum Type { Line, Arc, Circle, Ellipse, Poly, Spline } type = Line;
  int line = 0;
  std::string layer;
  Vec3 ext = Vec3::UnitZ();
  double v[9] = {};  // the entity's numbers, in dxflib's order
  int flags = 0, degree = 0;
  double elevation = 0.0;
  std::vector<Eigen::Vector4d> verts;  // polylines: x, y, z, bulge; splines: control points x, y, z, w
  std::vector<double> knots;
  std::vector<Vec3> fit;
};

// Collects entities from dxflib's callbacks; errors are raised afterwards, not
// from inside the library.
class Collector : public DL_CreationAdapter {
 public:
  std::vector<RawEntity> entities;
  std::map<std::string, int> ignored;  // entity type -> first line
  int insunits = -1;

  void processCodeValuePair(unsigned int code, const std::string&) override {
    ++group_;
    if (code == 0) {
      prevZero_ = curZero_;
      curZero_ = 2 * (group_ - 1) + 1;  // each group is two lines
    }
  }
  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS") insunits = value;
  }
  void addBlock(const DL_BlockData&) override { inBlock_ = true; }
  void endBlock() override { inBlock_ = false; }

  void addLine(const DL_LineData& d) override {
    if (RawEntity* e = start(RawEntity::Line)) set(*e, {d.x1, d.y1, d.z1, d.x2, d.y2, d.z2});
  }
  void addArc(const DL_ArcData& d) override {
    if (RawEntity* e = start(RawEntity::Arc)) set(*e, {d.cx, d.cy, d.cz, d.radius, d.angle1, d.angle2});
  }
  void addCircle(const DL_CircleData& d) override {
    if (RawEntity* e = start(RawEntity::Circle)) set(*e, {d.cx, d.cy, d.cz, d.radius});
  }
  void addEllipse(const DL_EllipseData& d) override {
    if (RawEntity* e = start(RawEntity::Ellipse))
      set(*e, {d.cx, d.cy, d.cz, d.mx, d.my, d.mz, d.ratio, d.angle1, d.angle2});
  }
  void addPolyline(const DL_PolylineData& d) override {
    if (RawEntity* e = start(RawEntity::Poly)) {
      e->flags = d.flags;
      e->elevation = d.elevation;
      current_ = entities.size() - 1;
    }
  }
  void addVertex(const DL_VertexData& d) override {
    if (RawEntity* e = open(RawEntity::Poly)) e->verts.emplace_back(d.x, d.y, d.z, d.bulge);
  }
  void endSequence() override { current_ = kNone; }
  void addSpline(const DL_SplineData& d) override {
    if (RawEntity* e = start(RawEntity::Spline)) {
      e->degree = static_cast<int>(d.degree);
      e->flags = d.flags;
      current_ = entities.size() - 1;
    }
  }
  void addControlPoint(const DL_ControlPointData& d) override {
    if (RawEntity* e = open(RawEntity::Spline)) e->verts.emplace_back(d.x, d.y, d.z, d.w);
  }
  void addKnot(const DL_KnotData& d) override {
    if (RawEntity* e = open(RawEntity::Spline)) e->knots.push_back(d.k);
  }
  void addFitPoint(const DL_FitPointData& d) override {
    if (RawEntity* e = open(RawEntity::Spline)) e->fit.emplace_back(d.x, d.y, d.z);
  }

  void addPoint(const DL_PointData&) override { ignore("POINT"); }
  void addXLine(const DL_XLineData&) override { ignore("XLINE"); }
  void addRay(const DL_RayData&) override { ignore("RAY"); }
  void addInsert(const DL_InsertData&) override { ignore("INSERT (block reference)"); }
  void addMText(const DL_MTextData&) override { ignore("MTEXT"); }
  void addText(const DL_TextData&) override { ignore("TEXT"); }
  void addAttribute(const DL_AttributeData&) override { ignore("ATTRIB"); }
  void addDimAlign(const DL_DimensionData&, const DL_DimAlignedData&) override { ignore("DIMENSION"); }
  void addDimLinear(const DL_DimensionData&, const DL_DimLinearData&) override { ignore("DIMENSION"); }
  void addDimRadial(const DL_DimensionData&, const DL_DimRadialData&) override { ignore("DIMENSION"); }
  void addDimDiametric(const DL_DimensionData&, const DL_DimDiametricData&) override { ignore("DIMENSION"); }
  void addDimAngular(const DL_DimensionData&, const DL_DimAngular2LData&) override { ignore("DIMENSION"); }
  void addDimAngular3P(const DL_DimensionData&, const DL_DimAngular3PData&) override { ignore("DIMENSION"); }
  void addDimOrdinate(const DL_DimensionData&, const DL_DimOrdinateData&) override { ignore("DIMENSION"); }
  void addLeader(const DL_LeaderData&) override { ignore("LEADER"); }
  void addHatch(const DL_HatchData&) override { ignore("HATCH"); }
  void addTrace(const DL_TraceData&) override { ignore("TRACE"); }
  void add3dFace(const DL_3dFaceData&) override { ignore("3DFACE"); }
  void addSolid(const DL_SolidData&) override { ignore("SOLID"); }
  void addImage(const DL_ImageData&) override { ignore("IMAGE"); }

 private:
  // The polyline or spline that vertices, control points and knots belong to
  // (an index: the vector may grow in between).
  RawEntity* open(RawEntity::Type t) {
    if (current_ == kNone || entities[current_].type != t) return nullptr;
    return &entities[current_];
  }
  RawEntity* start(RawEntity::Type t) {
    current_ = kNone;
    if (inBlock_) return nullptr;  // block definitions are only drawn through INSERT
    RawEntity e;
    e.type = t;
    e.line = prevZero_;
    e.layer = getAttributes().getLayer();
    const double* d = getExtrusion()->getDirection();
    e.ext = Vec3(d[0], d[1], d[2]);
    entities.push_back(std::move(e));
    return &entities.back();
  }
  static void set(RawEntity& e, std::initializer_list<double> vals) {
    std::size_t i = 0;
    for (double x : vals) e.v[i++] = x;
  }
  void ignore(const char* type) {
    if (!inBlock_) ignored.emplace(type, prevZero_);
  }
  long long group_ = 0;
  int prevZero_ = 0, curZero_ = 0;
  bool inBlock_ = false;
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t current_ = kNone;
};

double unitScale(int insunits, bool& known) {
  known = true;
  switch (insunits) {
    case 1: return 25.4;
    case 2: return 304.8;
    case 3: return 1609344.0;
    case 4: return 1.0;
    case 5: return 10.0;
    case 6: return 1000.0;
    case 7: return 1e6;
    case 8: return 25.4e-6;
    case 9: return 0.0254;
    case 10: return 914.4;
    case 11: return 1e-7;
    case 12: return 1e-6;
    case 13: return 1e-3;
    case 14: return 100.0;
    case 15: return 1e4;
    case 16: return 1e5;
    default: known = false; return 1.0;
  }
}

bool caseEqual(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

// Entities are drawn in their object coordinate system, which equals the world
// system when the extrusion is +Z and is mirrored in X (and Z) when it is -Z.
// Other extrusions would put arcs in tilted planes; they are refused.
struct Ocs {
  bool mirror = false;
  Vec3 toWorld(const Vec3& p) const { return mirror ? Vec3(-p.x(), p.y(), -p.z()) : p; }
};

class Converter {
 public:
  Converter(const std::string& path, double scale, DxfDrawing& out) : path_(path), s_(scale), out_(out) {}

  void add(const RawEntity& e) {
    first_ = out_.program.moves.size();
    switch (e.type) {
      case RawEntity::Line: {
        Vec3 a(e.v[0], e.v[1], e.v[2]), b(e.v[3], e.v[4], e.v[5]);
        if ((b - a).norm() * s_ < 1e-9) return warnOnce(e, "zero-length LINE entities are skipped");
        line(e, a * s_, b * s_);
        break;
      }
      case RawEntity::Arc:
      case RawEntity::Circle: {
        Ocs o = ocs(e, e.type == RawEntity::Arc ? "ARC" : "CIRCLE");
        double r = e.v[3];
        if (!(r > 0)) fail(e, std::string(e.type == RawEntity::Arc ? "ARC" : "CIRCLE") + " with a radius that is not positive");
        double a0 = 0.0, sweep = 2 * kPi;
        if (e.type == RawEntity::Arc) {
          a0 = e.v[4] * kPi / 180.0;
          sweep = std::fmod(e.v[5] - e.v[4], 360.0);
          if (sweep < 0) sweep += 360.0;
          if (sweep < 1e-12) fail(e, "ARC with equal start and end angles");
          sweep *= kPi / 180.0;
        }
        Vec3 c(e.v[0], e.v[1], e.v[2]);
        Vec3 cw = o.toWorld(c) * s_;
        if (o.mirror) {  // x -> -x turns angle a into pi - a and reverses the sense
          a0 = kPi - a0;
          sweep = -sweep;
        }
        arc(e, cw, r * s_, a0, sweep);
        break;
      }
      case RawEntity::Ellipse: ellipse(e); break;
      case RawEntity::Poly: polyline(e); break;
      case RawEntity::Spline: spline(e); break;
    }
    if (out_.program.moves.size() > first_)
      out_.pieces.push_back(PieceSpan{first_, out_.program.moves.size() - first_});
  }

 private:
  [[noreturn]] void fail(const RawEntity& e, const std::string& msg) const {
    throw InputError(SourceLoc{path_, e.line, e.line > 0 ? 1 : 0}, msg);
  }
  void warnOnce(const RawEntity& e, const std::string& msg) {
    for (const Warning& w : out_.program.warnings)
      if (w.message == msg) return;
    out_.program.warnings.push_back(Warning{SourceLoc{path_, e.line, e.line > 0 ? 1 : 0}, msg});
  }
  Ocs ocs(const RawEntity& e, const char* what) const {
    Vec3 n = e.ext.normalized();
    if (!n.allFinite() || std::fabs(std::fabs(n.z()) - 1.0) > 1e-9)
      fail(e, std::string(what) + " in a tilted plane (extrusion direction not +Z or -Z) is not supported");
    return Ocs{n.z() < 0};
  }
  Move base(const RawEntity& e, MoveKind k) const {
    Move m;
    m.kind = k;
    m.line = e.line;
    return m;
  }
  void line(const RawEntity& e, const Vec3& a, const Vec3& b) {
    Move m = base(e, MoveKind::Line);
    m.from = a;
    m.to = b;
    out_.program.moves.push_back(m);
  }
  void arc(const RawEntity& e, const Vec3& c, double r, double a0, double sweep) {
    Move m = base(e, MoveKind::Arc);
    m.center = c;
    m.radius = r;
    m.sweep = sweep;
    m.ccw = sweep > 0;
    m.from = c + r * Vec3(std::cos(a0), std::sin(a0), 0.0);
    m.to = std::fabs(sweep) >= 2 * kPi - 1e-12 ? m.from : Vec3(c + r * Vec3(std::cos(a0 + sweep), std::sin(a0 + sweep), 0.0));
    out_.program.moves.push_back(m);
  }
  void splineMove(const RawEntity& e, Spline s) {
    std::string bad = checkSpline(s);
    if (!bad.empty()) fail(e, "SPLINE: " + bad);
    Move m = base(e, MoveKind::Spline);
    m.from = splinePoint(s, splineT0(s));
    m.to = splinePoint(s, splineT1(s));
    m.spline = static_cast<std::uint32_t>(out_.program.splines.size());
    out_.program.splines.push_back(std::move(s));
    out_.program.moves.push_back(m);
  }
  void ellipse(const RawEntity& e);
  void polyline(const RawEntity& e);
  void spline(const RawEntity& e);

  const std::string& path_;
  double s_;
  DxfDrawing& out_;
  std::size_t first_ = 0;
};

void Converter::ellipse(const RawEntity& e) {
  // p(t) = c + cos t M + sin t (ratio N x M), exactly a rational quadratic
  // B-spline: quarter (or shorter) circular arcs mapped by that affine map.
  Vec3 c(e.v[0], e.v[1], e.v[2]), M(e.v[3], e.v[4], e.v[5]);
  double ratio = e.v[6], t0 = e.v[7], t1 = e.v[8];
  Vec3 n = e.ext.normalized();
  if (!(M.norm() > 0) || !(ratio > 0) || !n.allFinite()) fail(e, "ELLIPSE with a zero axis");
  Vec3 minor = ratio * n.cross(M);
  double sweep = std::fmod(t1 - t0, 2 * kPi);
  if (sweep <= 1e-12) sweep += 2 * kPi;
  int segs = static_cast<int>(std::ceil(sweep / (kPi / 2) - 1e-9));
  double d = sweep / segs, w = std::cos(d / 2);
  Spline s;
  s.form = Spline::Form::Nurbs;
  s.degree = 2;
  auto map = [&](double x, double y) { return Vec3((c + x * M + y * minor) * s_); };
  s.knots = {0, 0, 0};
  for (int k = 0; k < segs; ++k) {
    double a = t0 + k * d, b = a + d, m = a + d / 2;
    if (k == 0) {
      s.points.push_back(map(std::cos(a), std::sin(a)));
      s.weights.push_back(1.0);
    }
    s.points.push_back(map(std::cos(m) / w, std::sin(m) / w));
    s.weights.push_back(w);
    s.points.push_back(map(std::cos(b), std::sin(b)));
    s.weights.push_back(1.0);
    if (k + 1 < segs) {
      s.knots.push_back(k + 1);
      s.knots.push_back(k + 1);
    }
  }
  for (int k = 0; k < 3; ++k) s.knots.push_back(segs);
  splineMove(e, std::move(s));
}

void Converter::polyline(const RawEntity& e) {
  if (e.flags & (16 | 64)) return warnOnce(e, "POLYLINE meshes are skipped");
  bool is3d = (e.flags & 8) != 0;
  Ocs o = is3d ? Ocs{} : ocs(e, "POLYLINE");
  std::size_t n = e.verts.size();
  if (n < 2) return warnOnce(e, "polylines with fewer than two vertices are skipped");
  bool closed = (e.flags & 1) != 0;
  std::size_t segs = closed ? n : n - 1;
  for (std::size_t i = 0; i < segs; ++i) {
    const Eigen::Vector4d& a = e.verts[i];
    const Eigen::Vector4d& b = e.verts[(i + 1) % n];
    double za = is3d || a.z() != 0 ? a.z() : e.elevation, zb = is3d || b.z() != 0 ? b.z() : e.elevation;
    Vec3 p(a.x(), a.y(), za), q(b.x(), b.y(), zb);
    double chord = (q - p).head<2>().norm();
    if ((q - p).norm() * s_ < 1e-9) continue;
    double bulge = is3d ? 0.0 : a.w();
    if (std::fabs(bulge) < 1e-12 || chord == 0.0) {
      line(e, o.toWorld(p) * s_, o.toWorld(q) * s_);
      continue;
    }
    // bulge = tan(theta / 4), theta the included angle (> 0 counter-clockwise);
    // the centre lies (chord/2) / tan(theta/2) to the left of the chord.
    double theta = 4.0 * std::atan(bulge);
    Eigen::Vector2d pa(p.x(), p.y()), qb(q.x(), q.y()), dir = (qb - pa) / chord, left(-dir.y(), dir.x());
    Eigen::Vector2d ctr = (pa + qb) / 2.0 + (chord / 2.0) / std::tan(theta / 2.0) * left;
    double r = (pa - ctr).norm();
    Vec3 c3(ctr.x(), ctr.y(), za);
    Vec3 cw = o.toWorld(c3) * s_, pw = o.toWorld(p) * s_, qw = o.toWorld(q) * s_;
    Move m = base(e, MoveKind::Arc);
    m.center = cw;
    m.radius = r * s_;
    m.sweep = o.mirror ? -theta : theta;
    m.ccw = m.sweep > 0;
    m.from = pw;
    m.to = qw;
    out_.program.moves.push_back(m);
  }
}

void Converter::spline(const RawEntity& e) {
  if (e.verts.empty()) {
    std::vector<Vec3> pts;
    for (const Vec3& f : e.fit)
      if (pts.empty() || (f * s_ - pts.back()).norm() > 1e-9) pts.push_back(f * s_);
    if (pts.size() < 2) fail(e, "SPLINE without control points and with fewer than two fit points");
    Spline s = interpolateSpline(pts);
    return splineMove(e, std::move(s));
  }
  Spline s;
  s.degree = e.degree;
  s.knots = e.knots;
  bool rational = false;
  for (const Eigen::Vector4d& v : e.verts) {
    s.points.emplace_back(v.x() * s_, v.y() * s_, v.z() * s_);
    s.weights.push_back(v.w());
    rational = rational || v.w() != 1.0;
  }
  if (!rational) s.weights.clear();
  s.form = rational ? Spline::Form::Nurbs : Spline::Form::BSpline;
  splineMove(e, std::move(s));
}

}  // namespace

DxfDrawing readDxf(const std::string& path, const DxfOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0, 0}, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  checkDxfText(path, ss.str());

  Collector col;
  DL_Dxf dxf;
  if (!dxf.in(path, &col)) throw InputError(SourceLoc{path, 1, 1}, "cannot read the DXF file");

  DxfDrawing out;
  out.program.files.push_back(path);
  bool known = false;
  double scale = unitScale(col.insunits, known);
  if (options.units == DxfOptions::Units::Mm) scale = 1.0;
  else if (options.units == DxfOptions::Units::Inch) scale = 25.4;
  else if (!known)
    out.program.warnings.push_back(Warning{SourceLoc{path, 0, 0},
                                           "the header has no usable $INSUNITS: coordinates are taken as mm"});
  out.mmPerUnit = scale;
  for (const auto& [type, line] : col.ignored)
    out.program.warnings.push_back(Warning{SourceLoc{path, line, line > 0 ? 1 : 0}, "DXF " + type + " entities are ignored"});

  Converter conv(path, scale, out);
  for (const RawEntity& e : col.entities) {
    if (!options.layer.empty() && !caseEqual(e.layer, options.layer)) {
      bool seen = false;
      for (const auto& l : out.layers) seen = seen || l == e.layer;
      if (!seen) out.layers.push_back(e.layer);
      continue;
    }
    std::size_t before = out.pieces.size();
    conv.add(e);
    if (out.pieces.size() > before) {
      bool seen = false;
      for (const auto& l : out.layers) seen = seen || l == e.layer;
      if (!seen) out.layers.push_back(e.layer);
    }
  }
  return out;
}

}  // namespace cl::gcode
