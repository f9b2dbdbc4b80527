// Motion of one block: straight moves, arcs and helices in any plane (R or
// I/J/K centres, P turns), G5/G5.1/G5.2 splines, polar end points, G28/G30.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "gcode/interp.h"
#include "gcode/spline_math.h"
#include "gcode/summary.h"

namespace cl::gcode {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
// LinuxCNC's arc tolerances (interp_internal.hh): an I/J/K arc is refused when the
// radius to its end differs from the radius to its start by more than
// CENTER_ARC_RADIUS_TOLERANCE (2*0.01*sqrt(2) mm in G21, 2*0.001*sqrt(2) inch in
// G20) or by more than SPIRAL_RELATIVE_TOLERANCE = 0.1 % of the radius; radii
// below RADIUS_TOLERANCE (0.00005 inch = 0.00127 mm) count as zero, and an R
// arc may miss its end point by that much.
constexpr double kArcAbsTolMm = 2 * 0.01 * std::numbers::sqrt2;
constexpr double kArcAbsTolInch = 2 * 0.001 * std::numbers::sqrt2;
constexpr double kArcRelTol = 0.001;
constexpr double kRadiusTolMm = 0.00005 * 25.4;

struct Axes {
  int a1, a2, n;  // first and second arc axis, plane normal
};
Axes planeAxes(Plane p) {
  switch (p) {
    case Plane::XY: return {0, 1, 2};
    case Plane::ZX: return {2, 0, 1};
    case Plane::YZ: return {1, 2, 0};
  }
  return {0, 1, 2};
}
const char* planeCode(Plane p) { return p == Plane::XY ? "G17" : p == Plane::ZX ? "G18" : "G19"; }
const char* planeLabel(Plane p) { return p == Plane::XY ? "XY" : p == Plane::ZX ? "XZ" : "YZ"; }

std::string fmtG(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string fmt4(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

}  // namespace

Vec3 Interp::offsets() const { return coord_[static_cast<std::size_t>(modal_.coordSystem)] + g92_; }
Vec3 Interp::programPos() const { return (pos_ - offsets()) / unit(); }

Vec3 Interp::endPoint(const Block& b, bool machine, const Cursor& c) const {
  Vec3 e = pos_;
  double u = unit();
  Vec3 off = offsets();
  if (b.polarRadius.set || b.polarAngle.set) {
    int col = b.polarRadius.set ? b.polarRadius.col : b.polarAngle.col;
    if (machine) c.fail(col, "polar coordinates cannot be used with G53");
    if (modal_.plane != Plane::XY) c.fail(col, "polar coordinates (@, ^) need the XY plane (G17)");
    if (b.has('x') || b.has('y')) c.fail(col, "polar coordinates (@, ^) cannot be combined with X or Y");
    // Radius and angle about the origin of the current coordinate system;
    // in G91 both are increments of the current polar position.
    Vec3 p = programPos();
    double r0 = std::hypot(p.x(), p.y()), a0 = std::atan2(p.y(), p.x());
    double r = b.polarRadius.set ? b.polarRadius.v : (modal_.incremental ? 0.0 : r0);
    double a = b.polarAngle.set ? b.polarAngle.v * kDeg : (modal_.incremental ? 0.0 : a0);
    if (modal_.incremental) {
      r += r0;
      a += a0;
    }
    e.x() = r * std::cos(a) * u + off.x();
    e.y() = r * std::sin(a) * u + off.y();
  }
  for (int k = 0; k < 3; ++k) {
    char l = static_cast<char>('x' + k);
    if (!b.has(l)) continue;
    double v = b.get(l) * u;
    if (machine) e[k] = v;
    else if (modal_.incremental) e[k] = pos_[k] + v;
    else e[k] = v + off[k];
  }
  // As for scenario paths: beyond +-1e9 mm lengths and distances lose every digit.
  for (int k = 0; k < 3; ++k)
    if (!(std::fabs(e[k]) <= 1e9)) {
      char l = static_cast<char>('x' + k);
      c.fail(b.has(l) ? b[l].col : 1, std::string(1, static_cast<char>('X' + k)) + " = " + fmtG(e[k]) +
                                          " mm (machine) is beyond the reach of a path: coordinates are limited to "
                                          "+-1e+09 mm");
    }
  return e;
}

double Interp::feedFor(const Block& b, const Cursor& c, int col, const char* what, double lengthMm) const {
  switch (modal_.feedMode) {
    case 930: {  // inverse time: F = 1 / minutes for this move
      if (!b.has('f')) c.fail(col, std::string(what) + " in inverse time mode (G93) needs an F word");
      if (b.get('f') <= 0) c.fail(b['f'].col, "F must be positive in inverse time mode (G93)");
      return lengthMm * b.get('f') / 60.0;
    }
    case 950:
      if (modal_.feed <= 0) c.fail(col, std::string(what) + " with zero feed rate (no F word yet)");
      if (modal_.speed <= 0)
        c.fail(col, std::string(what) + " in feed per revolution mode (G95) with zero spindle speed");
      return modal_.feed * modal_.speed / 60.0;
    default:
      if (modal_.feed <= 0) c.fail(col, std::string(what) + " with zero feed rate (no F word yet)");
      return modal_.feed / 60.0;
  }
}

void Interp::addLine(MoveKind kind, const Vec3& to, double feed) {
  if ((to - pos_).norm() > 1e-9) {
    Move m;
    m.kind = kind;
    m.file = static_cast<std::uint16_t>(src_);
    m.line = static_cast<int>(line_ + 1);
    m.feed = kind == MoveKind::Rapid ? 0.0 : feed;
    m.from = pos_;
    m.to = to;
    out_.moves.push_back(m);
  }
  pos_ = to;
}

void Interp::runMotion(int code, const Block& b, const Cursor& c, int col) {
  bool g53 = b.gCodeOf(kGNonModal) == 530;
  if (nurbsOpen_ && code != 52 && code != 53)
    c.fail(col, "the G5.2 NURBS must be closed with G5.3 before " + gName(code));
  bool cannedCycle = code == 730 || code == 740 || (code >= 810 && code <= 890);
  if (!cannedCycle) cycleIlValid_ = false;
  if (code != 50) g5Valid_ = false;
  switch (code) {
    case 0:
      addLine(MoveKind::Rapid, endPoint(b, g53, c), 0.0);
      break;
    case 10: {
      Vec3 e = endPoint(b, g53, c);
      addLine(MoveKind::Line, e, feedFor(b, c, col, "G1", (e - pos_).norm()));
      break;
    }
    case 20:
    case 30:
      arc(code == 30, b, c, col);
      break;
    case 50:
    case 51:
      spline(code, b, c, col);
      break;
    case 52:
    case 53:
      nurbs(code, b, c, col);
      break;
    case 330:
    case 331: {  // spindle-synchronized: K is the distance per revolution
      if (!b.has('k') || b.get('k') <= 0) c.fail(col, gName(code) + " needs a positive K (distance per revolution)");
      if (modal_.speed <= 0) c.fail(col, gName(code) + " with zero spindle speed");
      double feed = b.get('k') * unit() * modal_.speed / 60.0;
      Vec3 start = pos_;
      addLine(MoveKind::Line, endPoint(b, false, c), feed);
      if (code == 331) addLine(MoveKind::Line, start, feed);  // the tap comes back out
      break;
    }
    case 800:
      break;
    default:
      runCycle(code, b, c, col);
      return;  // sets the motion mode itself
  }
  modal_.motion = code == 53 ? 800 : code;
}

void Interp::arc(bool ccw, const Block& b, const Cursor& c, int col) {
  const char* gn = ccw ? "G3" : "G2";
  Axes ax = planeAxes(modal_.plane);
  const char ijk[3] = {'i', 'j', 'k'};
  const char xyz[3] = {'x', 'y', 'z'};
  char o1 = ijk[ax.a1], o2 = ijk[ax.a2], on = ijk[ax.n];
  bool centre = b.has('i') || b.has('j') || b.has('k');
  bool radius = b.has('r');
  if (!centre && !radius) c.fail(col, std::string(gn) + " needs a centre (I, J, K) or a radius (R)");
  if (centre && radius) c.fail(b['r'].col, "an arc cannot have both R and I/J/K");
  if (b.has(on))
    c.fail(b[on].col, std::string(1, static_cast<char>(on - 32)) + " word in a " + planeCode(modal_.plane) + " arc (" +
                          planeLabel(modal_.plane) + " plane)");
  bool polar = b.polarRadius.set || b.polarAngle.set;
  if (radius && !b.has(xyz[ax.a1]) && !b.has(xyz[ax.a2]) && !polar)
    c.fail(col, std::string(gn) + " with R needs an end point: " + static_cast<char>(xyz[ax.a1] - 32) + " or " +
                    static_cast<char>(xyz[ax.a2] - 32) + " in " + planeCode(modal_.plane));
  int turns = 1;
  if (b.has('p')) {
    if (!Evaluator::nearInteger(b.get('p')) || b.get('p') < 1 || b.get('p') > 65535)
      c.fail(b['p'].col, "P (the number of turns) must be a whole number from 1 to 65535");
    turns = static_cast<int>(std::llround(b.get('p')));
  }
  Vec3 end = endPoint(b, false, c);
  double u = unit();
  Eigen::Vector2d s(pos_[ax.a1], pos_[ax.a2]), e(end[ax.a1], end[ax.a2]), ctr;
  double chord = (e - s).norm();
  double endRadius = 0.0;  // a spiral's radius at the end (0 = a circle)
  const char* un = modal_.inch ? "inch" : "mm";
  if (radius) {
    int rcol = b['r'].col;
    double R = b.get('r') * u, absR = std::fabs(R);
    if (chord == 0.0)
      c.fail(rcol, "an R arc cannot end where it starts (use I/J/K for a full circle)");
    double half = chord / 2.0;
    if (half - absR > kRadiusTolMm)
      c.fail(rcol, "arc radius R = " + fmt4(absR / u) + " " + un + " is too small to reach the end point (half the chord is " +
                       fmt4(half / u) + ")");
    if (half / absR > 1.0 - 1e-12) half = absR;
    // Centre on the chord's perpendicular bisector, left of the chord for a
    // counter-clockwise arc of less than half a turn (R < 0: the longer arc).
    Eigen::Vector2d dir = (e - s) / chord, left(-dir.y(), dir.x());
    double side = (ccw == (R > 0)) ? 1.0 : -1.0;
    ctr = (s + e) / 2.0 + side * std::sqrt(std::max(0.0, absR * absR - half * half)) * left;
  } else {
    Vec3 off = offsets();
    auto word = [&](char l) {
      if (b.has(l)) return b.get(l) * u;
      if (modal_.arcAbsolute)
        c.fail(col, std::string(1, static_cast<char>(l - 32)) + " word missing in an absolute-centre arc (G90.1)");
      return 0.0;
    };
    double i1 = word(o1), i2 = word(o2);
    ctr = modal_.arcAbsolute ? Eigen::Vector2d(i1 + off[ax.a1], i2 + off[ax.a2]) : s + Eigen::Vector2d(i1, i2);
    double r1 = (s - ctr).norm(), r2 = (e - ctr).norm();
    if (r1 < kRadiusTolMm || r2 < kRadiusTolMm) c.fail(col, std::string(gn) + ": zero-radius arc");
    // LinuxCNC (interp_arc.cc) refuses the arc only when the radii differ by more
    // than 100 times the absolute tolerance, or by more than the absolute
    // tolerance *and* 0.1 % of the radius; otherwise it cuts a spiral about the
    // programmed centre, which is what the move describes (radiusEnd below).
    double err = std::fabs(r1 - r2), tol = modal_.inch ? kArcAbsTolInch * 25.4 : kArcAbsTolMm;
    if (err > 100.0 * tol || (err > tol && err / std::max(r1, r2) > kArcRelTol))
      c.fail(col, std::string(gn) + " end point is not on the arc: radius " + fmt4(r1 / u) + " at the start, " +
                      fmt4(r2 / u) + " at the end (" + un + "); LinuxCNC allows " + fmt4(tol / u) + " " + un +
                      " or 0.1 % of the radius, and never more than " + fmt4(100.0 * tol / u));
    // Differences within rounding (1e-12 relative) stay a circle.
    if (chord > 1e-9 && err > 1e-12 * std::max(r1, r2)) endRadius = r2;
  }
  double rad = (s - ctr).norm();
  double a0 = std::atan2(s.y() - ctr.y(), s.x() - ctr.x());
  double a1 = std::atan2(e.y() - ctr.y(), e.x() - ctr.x());
  double sweep;
  if (chord <= 1e-9) {
    sweep = 2.0 * kPi * turns;  // a full circle per turn
  } else {
    double d = std::remainder(a1 - a0, 2.0 * kPi);  // (-pi, pi]
    if (ccw && d <= 0) d += 2.0 * kPi;
    if (!ccw && d >= 0) d -= 2.0 * kPi;
    sweep = std::fabs(d) + 2.0 * kPi * (turns - 1);
  }
  double rise = end[ax.n] - pos_[ax.n];
  double length = std::hypot((endRadius > 0.0 ? 0.5 * (rad + endRadius) : rad) * sweep, rise);
  Move m;
  m.kind = MoveKind::Arc;
  m.plane = modal_.plane;
  m.ccw = ccw;
  m.file = static_cast<std::uint16_t>(src_);
  m.line = static_cast<int>(line_ + 1);
  m.turns = static_cast<std::uint16_t>(turns);
  m.from = pos_;
  m.to = end;
  m.center = pos_;
  m.center[ax.a1] = ctr.x();
  m.center[ax.a2] = ctr.y();
  m.radius = rad;
  m.radiusEnd = endRadius;
  m.sweep = ccw ? sweep : -sweep;
  if (endRadius > 0.0) length = moveLength(out_, m);  // the spiral's exact length
  m.feed = feedFor(b, c, col, gn, length);
  out_.moves.push_back(m);
  pos_ = end;
}

void Interp::spline(int code, const Block& b, const Cursor& c, int col) {
  std::string gn = gName(code);
  if (modal_.plane != Plane::XY) c.fail(col, gn + " splines need the XY plane (G17)");
  if (b.has('z')) c.fail(b['z'].col, gn + " splines cannot move Z");
  double u = unit();
  Vec3 end = endPoint(b, false, c);
  Spline s;
  if (code == 51) {
    if (!b.has('i') || !b.has('j')) c.fail(col, "G5.1 needs both I and J");
    Vec3 cp = pos_ + Vec3(b.get('i') * u, b.get('j') * u, 0.0);
    s.form = Spline::Form::Quadratic;
    s.degree = 2;
    s.points = {pos_, cp, end};
    s.knots = {0, 0, 0, 1, 1, 1};
  } else {
    if (b.has('i') != b.has('j')) c.fail(col, "G5 needs both I and J, or neither");
    double di = 0, dj = 0;
    if (b.has('i')) {
      di = b.get('i') * u;
      dj = b.get('j') * u;
    } else if (g5Valid_) {  // continue tangentially from the previous G5
      di = g5I_;
      dj = g5J_;
    } else {
      c.fail(col, "G5 without I and J must follow another G5");
    }
    if (!b.has('p') || !b.has('q')) c.fail(col, "G5 needs P and Q (the second control point, relative to the end)");
    Vec3 cp1 = pos_ + Vec3(di, dj, 0.0);
    Vec3 cp2 = end + Vec3(b.get('p') * u, b.get('q') * u, 0.0);
    s.form = Spline::Form::Cubic;
    s.degree = 3;
    s.points = {pos_, cp1, cp2, end};
    s.knots = {0, 0, 0, 0, 1, 1, 1, 1};
    g5I_ = -b.get('p') * u;
    g5J_ = -b.get('q') * u;
    g5Valid_ = true;
  }
  double length = splineLength(s);
  double feed = feedFor(b, c, col, gn.c_str(), length);
  if (length > 1e-9) {
    Move m;
    m.kind = MoveKind::Spline;
    m.file = static_cast<std::uint16_t>(src_);
    m.line = static_cast<int>(line_ + 1);
    m.feed = feed;
    m.from = pos_;
    m.to = end;
    m.spline = static_cast<std::uint32_t>(out_.splines.size());
    out_.splines.push_back(std::move(s));
    out_.moves.push_back(m);
  }
  pos_ = end;
}

void Interp::nurbs(int code, const Block& b, const Cursor& c, int col) {
  if (code == 53) {
    if (!nurbsOpen_) c.fail(col, "G5.3 without an open G5.2 NURBS");
    if (static_cast<int>(nurbsPts_.size()) < nurbsOrder_)
      c.fail(col, "the G5.2 NURBS needs at least L = " + std::to_string(nurbsOrder_) + " control points, it has " +
                      std::to_string(nurbsPts_.size()));
    Spline s;
    s.form = Spline::Form::Nurbs;
    s.degree = nurbsOrder_ - 1;
    s.points = nurbsPts_;
    s.weights = nurbsW_;
    // LinuxCNC's clamped uniform knots: order zeros, 1 .. n-order+1, then
    // n-order+2 repeated order times (nurbs_additional_functions.cc).
    int n = static_cast<int>(s.points.size()) - 1, k = nurbsOrder_;
    for (int i = 0; i <= n + k; ++i) s.knots.push_back(i < k ? 0.0 : i <= n ? i - k + 1 : n - k + 2);
    double length = splineLength(s);
    double feed = feedFor(b, c, col, "G5.2", length);
    Vec3 end = s.points.back();
    Move m;
    m.kind = MoveKind::Spline;
    m.file = static_cast<std::uint16_t>(src_);
    m.line = nurbsLine_;
    m.feed = feed;
    m.from = pos_;
    m.to = end;
    m.spline = static_cast<std::uint32_t>(out_.splines.size());
    out_.splines.push_back(std::move(s));
    if (length > 1e-9) out_.moves.push_back(m);
    pos_ = end;
    nurbsOpen_ = false;
    return;
  }
  if (modal_.plane != Plane::XY) c.fail(col, "G5.2 NURBS need the XY plane (G17)");
  if (b.has('z')) c.fail(b['z'].col, "G5.2 NURBS cannot move Z");
  bool hx = b.has('x'), hy = b.has('y');
  if (hx != hy) c.fail(col, "G5.2 control points need both X and Y");
  if (!nurbsOpen_) {
    // The current position is the first control point; a P without X and Y
    // on the opening block is its weight.
    nurbsOpen_ = true;
    nurbsOrder_ = 3;
    nurbsLine_ = static_cast<int>(line_ + 1);
    nurbsCol_ = col;
    nurbsPts_.assign(1, pos_);
    nurbsW_.assign(1, (!hx && b.has('p') && b.get('p') > 0) ? b.get('p') : 1.0);
  } else if (!hx && b.has('p')) {
    c.fail(b['p'].col, "a weight P without X and Y is allowed only on the first G5.2 block");
  }
  if (b.has('l')) {
    if (!Evaluator::nearInteger(b.get('l')) || b.get('l') < 3 || b.get('l') > kMaxSplineDegree + 1)
      c.fail(b['l'].col, "the NURBS order L must be a whole number from 3 to " + std::to_string(kMaxSplineDegree + 1));
    nurbsOrder_ = static_cast<int>(std::llround(b.get('l')));
  }
  if (hx) {
    if (!b.has('p') || b.get('p') <= 0) c.fail(col, "every G5.2 control point needs a positive weight P");
    // As in LinuxCNC the current position stays at the start until G5.3, so
    // incremental control points are relative to the start of the NURBS.
    nurbsPts_.push_back(endPoint(b, false, c));
    nurbsW_.push_back(b.get('p'));
  }
}

void Interp::reference(int code, const Block& b, const Cursor& c) {
  const Vec3& home = code == 280 ? home28_ : home30_;
  if (!(b.has('x') || b.has('y') || b.has('z'))) {
    addLine(MoveKind::Rapid, home, 0.0);
    return;
  }
  // Through the programmed intermediate point, then home on the named axes only.
  addLine(MoveKind::Rapid, endPoint(b, false, c), 0.0);
  Vec3 e = pos_;
  for (int k = 0; k < 3; ++k)
    if (b.has(static_cast<char>('x' + k))) e[k] = home[k];
  addLine(MoveKind::Rapid, e, 0.0);
}

}  // namespace cl::gcode
