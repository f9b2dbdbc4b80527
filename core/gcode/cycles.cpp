// Canned cycles G73, G74, G81-G87, G89 expanded into rapid and feed moves, in
// any plane, with G98/G99 retract, L repeats and G91 increments, following
// LinuxCNC's interp_cycles.cc: before the first hole the tool rises to R if it
// is below it; each repeat moves in the plane at the current height, drops to R,
// runs the cycle and ends at the clearance height (R for G99, the initial level
// for G98, whichever is higher).
#include <cmath>

#include "gcode/interp.h"

namespace cl::gcode {

namespace {

struct CycleAxes {
  int a, b, c;  // the two axes of the plane and the drilling axis
};
CycleAxes cycleAxes(Plane p) {
  switch (p) {
    case Plane::XY: return {0, 1, 2};
    case Plane::ZX: return {2, 0, 1};  // LinuxCNC convert_cycle_zx: aa = Z, bb = X, cc = Y
    case Plane::YZ: return {1, 2, 0};
  }
  return {0, 1, 2};
}

char up(int axis) { return static_cast<char>('X' + axis); }
char low(int axis) { return static_cast<char>('x' + axis); }

}  // namespace

void Interp::runCycle(int code, const Block& b, const Cursor& c, int col) {
  std::string gn = gName(code);
  if (modal_.feedMode == 930) c.fail(col, "canned cycles cannot run in inverse time mode (G93)");
  double feed = feedFor(b, c, col, gn.c_str(), 0.0);
  // Polar hole positions (@ radius, ^ angle about the program origin), as
  // LinuxCNC's own polar.ngc and hole-circle.ngc use them: in G90 every repeat
  // drills the given point; in G91 each repeat adds @ and ^ to the polar
  // coordinates of the previous hole, so `G91 G81 ^60 L6` drills a bolt circle.
  bool polar = b.polarRadius.set || b.polarAngle.set;
  if (polar) {
    int pcol = b.polarRadius.set ? b.polarRadius.col : b.polarAngle.col;
    if (modal_.plane != Plane::XY) c.fail(pcol, "polar coordinates (@, ^) need the XY plane (G17)");
    if (b.has('x') || b.has('y')) c.fail(pcol, "polar coordinates (@, ^) cannot be combined with X or Y");
  }
  CycleAxes ax = cycleAxes(modal_.plane);
  bool sticky = modal_.motion == code;  // the same cycle continues: R, depth, P, Q are remembered

  double R = 0.0;
  if (b.has('r')) R = b.get('r');
  else if (sticky) R = cycleR_;
  else c.fail(col, gn + " needs R (the retract plane) the first time");
  long long repeats = 1;
  if (b.has('l')) {
    if (!Evaluator::nearInteger(b.get('l')) || b.get('l') < 1)
      c.fail(b['l'].col, "L (the number of repeats) must be a whole number >= 1");
    repeats = std::llround(b.get('l'));
    if (repeats > opt_.maxLoopIterations) c.fail(b['l'].col, "L is larger than max_loop_iterations");
  }
  char depthL = low(ax.c);
  if (!sticky && !b.has(depthL))
    c.fail(col, gn + " needs " + up(ax.c) + " (the bottom of the hole) the first time");
  double depthWord = b.has(depthL) ? b.get(depthL) : cycleCC_;

  double dwell = 0.0, peck = 0.0;
  if (code == 820 || code == 860 || code == 890) {
    if (!sticky && !b.has('p')) c.fail(col, gn + " needs P (the dwell time in seconds)");
    dwell = b.has('p') ? b.get('p') : cycleP_;
  } else if (code == 740 || code == 840) {
    dwell = b.has('p') ? b.get('p') : cycleP_;
  }
  if (dwell < 0) c.fail(b['p'].col, "the dwell time P must not be negative");
  if (code == 730 || code == 830) {
    if (!sticky && !b.has('q')) c.fail(col, gn + " needs Q (the peck depth)");
    peck = b.has('q') ? b.get('q') : cycleQ_;
    if (peck <= 0) c.fail(b.has('q') ? b['q'].col : col, "Q (the peck depth) must be positive");
  }
  double bi = 0, bj = 0, bk = 0;
  if (code == 870) {
    for (char l : {'i', 'j', 'k'})
      if (!sticky && !b.has(l)) c.fail(col, std::string("G87 needs ") + static_cast<char>(l - 32) + " the first time");
    bi = b.has('i') ? b.get('i') : cycleI_;
    bj = b.has('j') ? b.get('j') : cycleJ_;
    bk = b.has('k') ? b.get('k') : cycleK_;
  }

  // Everything below is in program coordinates and units, as in LinuxCNC.
  double u = unit();
  Vec3 off = offsets();
  Vec3 pp = programPos();
  double curC = pp[ax.c];
  double oldC;
  if (cycleIlValid_) {
    oldC = cycleIl_;
  } else {
    oldC = cycleIl_ = curC;
    cycleIlValid_ = true;
  }
  double aa = pp[ax.a], bb = pp[ax.b], incA = 0.0, incB = 0.0, r, bottom;
  if (modal_.incremental) {
    if (b.has(low(ax.a))) incA = b.get(low(ax.a));
    if (b.has(low(ax.b))) incB = b.get(low(ax.b));
    r = R + oldC;
    bottom = r + depthWord;
  } else {
    if (b.has(low(ax.a))) aa = b.get(low(ax.a));
    if (b.has(low(ax.b))) bb = b.get(low(ax.b));
    r = R;
    bottom = depthWord;
  }
  if (r < bottom) c.fail(col, gn + ": R is below the bottom of the hole (" + up(ax.c) + ")");
  if (code == 730 || code == 830) {
    double pecks = (r - bottom) / peck;
    if (pecks > 100000) c.fail(b.has('q') ? b['q'].col : col, gn + " would need more than 100000 pecks (Q too small)");
  }
  double middle = code == 870 ? (modal_.incremental ? bottom + bk : bk) : 0.0;

  auto point = [&](double va, double vb, double vc) {
    Vec3 p;
    p[ax.a] = va;
    p[ax.b] = vb;
    p[ax.c] = vc;
    return Vec3(p * u + off);
  };
  auto rapid = [&](double va, double vb, double vc) { addLine(MoveKind::Rapid, point(va, vb, vc), 0.0); };
  auto cut = [&](double va, double vb, double vc) { addLine(MoveKind::Line, point(va, vb, vc), feed); };

  if (oldC < r) {  // below the R plane: straight up to it first
    rapid(pp[ax.a], pp[ax.b], r);
    oldC = r;
    curC = r;
  }
  double clear = modal_.retractToR ? r : oldC;
  // G73/G83 back off 0.010 inch (0.254 mm) above the previous depth.
  double delta = modal_.inch ? 0.010 : 0.254;
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  for (long long k = 0; k < repeats; ++k) {
    if (polar) {  // the XY plane: aa = x, bb = y
      double r0 = std::hypot(aa, bb), a0 = std::atan2(bb, aa);
      double rr = b.polarRadius.set ? b.polarRadius.v : (modal_.incremental ? 0.0 : r0);
      double an = b.polarAngle.set ? b.polarAngle.v * kDeg : (modal_.incremental ? 0.0 : a0);
      if (modal_.incremental) {
        rr += r0;
        an += a0;
      }
      aa = rr * std::cos(an);
      bb = rr * std::sin(an);
    } else {
      aa += incA;
      bb += incB;
    }
    rapid(aa, bb, curC);
    if (oldC != r) rapid(aa, bb, r);
    switch (code) {
      case 810: cut(aa, bb, bottom); rapid(aa, bb, clear); break;
      case 820: case 860:
        cut(aa, bb, bottom);
        out_.dwellSeconds += dwell;
        rapid(aa, bb, clear);
        break;
      case 830:
      case 730: {
        double d = r - peck;
        for (; d > bottom; d -= peck) {
          cut(aa, bb, d);
          if (code == 830) rapid(aa, bb, r);
          rapid(aa, bb, d + delta);
        }
        cut(aa, bb, bottom);
        rapid(aa, bb, clear);
        break;
      }
      case 740: case 840: case 890:  // feed in, dwell, feed out
        cut(aa, bb, bottom);
        out_.dwellSeconds += dwell;
        cut(aa, bb, clear);
        break;
      case 850: cut(aa, bb, bottom); cut(aa, bb, r); rapid(aa, bb, clear); break;
      case 870: {  // back boring: enter offset, come back under the bore, cut upward
        double oa = aa + bi, ob = bb + bj;
        rapid(oa, ob, r);
        rapid(oa, ob, bottom);
        rapid(aa, bb, bottom);
        cut(aa, bb, middle);
        cut(aa, bb, bottom);
        rapid(oa, ob, bottom);
        rapid(oa, ob, clear);
        rapid(aa, bb, clear);
        break;
      }
      default: c.fail(col, gn + " is not a canned cycle");
    }
    curC = clear;
  }
  cycleR_ = R;
  cycleCC_ = depthWord;
  if (b.has('p')) cycleP_ = dwell;
  if (code == 730 || code == 830) cycleQ_ = peck;
  if (code == 870) {
    cycleI_ = bi;
    cycleJ_ = bj;
    cycleK_ = bk;
  }
  modal_.motion = code;
}

}  // namespace cl::gcode
