#include "gcode/summary.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "gcode/path_build.h"
#include "gcode/spline_math.h"

namespace cl::gcode {

namespace {

struct Frame {
  Vec3 e1, e2;
  int a1, a2, n;
};
Frame planeFrame(Plane p) {
  switch (p) {
    case Plane::XY: return {Vec3::UnitX(), Vec3::UnitY(), 0, 1, 2};
    case Plane::ZX: return {Vec3::UnitZ(), Vec3::UnitX(), 2, 0, 1};
    case Plane::YZ: return {Vec3::UnitY(), Vec3::UnitZ(), 1, 2, 0};
  }
  return {Vec3::UnitX(), Vec3::UnitY(), 0, 1, 2};
}

double startAngle(const Move& m, const Frame& f) {
  return std::atan2(m.from[f.a2] - m.center[f.a2], m.from[f.a1] - m.center[f.a1]);
}

void grow(Summary& s, const Vec3& q, bool& first) {
  if (first) {
    s.lo = s.hi = q;
    first = false;
  } else {
    s.lo = s.lo.cwiseMin(q);
    s.hi = s.hi.cwiseMax(q);
  }
}

}  // namespace

double moveLength(const Program& p, const Move& m) {
  switch (m.kind) {
    case MoveKind::Rapid:
    case MoveKind::Line: return (m.to - m.from).norm();
    case MoveKind::Arc: {
      Frame f = planeFrame(m.plane);
      if (m.radiusEnd > 0.0) return makeMoveCurve(p, m)->length();  // a spiral: closed form in core/geometry
      return std::hypot(m.radius * m.sweep, m.to[f.n] - m.from[f.n]);
    }
    case MoveKind::Spline: return splineLength(p.splines[m.spline]);
  }
  return 0.0;
}

Summary summarize(const Program& p, double rapidMmS, double defaultFeedMmS) {
  Summary s;
  bool first = true;
  std::vector<Vec3> samples;
  for (const Move& m : p.moves) {
    double len = moveLength(p, m);
    ++s.moves;
    if (m.kind == MoveKind::Rapid) {
      ++s.rapidMoves;
      s.rapidLength += len;
      if (rapidMmS > 0) s.rapidTime += len / rapidMmS;
    } else {
      ++s.feedMoves;
      s.feedLength += len;
      double f = m.feed > 0 ? m.feed : defaultFeedMmS;
      if (f > 0) s.feedTime += len / f;
      else s.feedTimeKnown = false;
    }
    grow(s, m.from, first);
    grow(s, m.to, first);
    switch (m.kind) {
      case MoveKind::Rapid:
      case MoveKind::Line: ++s.lines; break;
      case MoveKind::Arc: {
        ++s.arcs;
        // Exact box: the circle's extremes along e1 and e2 (angles 0, 90, 180,
        // 270 degrees) that the sweep passes; the normal direction is linear.
        Frame f = planeFrame(m.plane);
        double a0 = startAngle(m, f);
        for (int q = 0; q < 4; ++q) {
          double th = q * std::numbers::pi / 2.0;
          double d = m.sweep > 0 ? std::fmod(th - a0 + 8 * std::numbers::pi, 2 * std::numbers::pi)
                                 : std::fmod(a0 - th + 8 * std::numbers::pi, 2 * std::numbers::pi);
          if (d > std::fabs(m.sweep)) continue;
          Vec3 pt = m.center;
          // A spiral's radius at that angle (its true extreme is within k^2 / (2 r)
          // of this, k = the radius change per radian: below 1e-6 mm for
          // LinuxCNC's tolerances).
          double r = m.radiusEnd > 0.0 ? m.radius + (m.radiusEnd - m.radius) * d / std::fabs(m.sweep) : m.radius;
          pt[f.a1] += r * std::cos(th);
          pt[f.a2] += r * std::sin(th);
          pt[f.n] = m.from[f.n] + (m.to[f.n] - m.from[f.n]) * d / std::fabs(m.sweep);
          grow(s, pt, first);
        }
        break;
      }
      case MoveKind::Spline:
        ++s.splines;
        samples.clear();
        sampleSpline(p.splines[m.spline], 32, samples);
        for (const Vec3& q : samples) grow(s, q, first);
        break;
    }
  }
  s.lines -= s.rapidMoves;  // rapids were counted with the lines above
  s.dwellTime = p.dwellSeconds;
  return s;
}

}  // namespace cl::gcode
