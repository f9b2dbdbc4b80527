#include "gcode/path_build.h"

#include "gcode/summary.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gcode/spline_math.h"
#include "geometry/curves.h"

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

}  // namespace

std::unique_ptr<geo::Curve> makeMoveCurve(const Program& p, const Move& m) {
  switch (m.kind) {
    case MoveKind::Rapid:
    case MoveKind::Line:
      return geo::makeLine(m.from, m.to);
    case MoveKind::Arc: {
      Frame f = planeFrame(m.plane);
      geo::ArcSpec a;
      a.center = m.center;
      a.e1 = f.e1;
      a.e2 = f.e2;
      a.radius = m.radius;
      a.start = startAngle(m, f);
      a.sweep = m.sweep;
      a.rise = m.to[f.n] - m.from[f.n];
      a.endRadius = m.radiusEnd;
      return geo::makeArc(a);
    }
    case MoveKind::Spline: {
      const Spline& s = p.splines[m.spline];
      if (s.weights.empty()) return geo::makeBSpline(s.degree, s.points, s.knots);
      return geo::makeNurbs(s.degree, s.points, s.weights, s.knots);
    }
  }
  return geo::makeLine(m.from, m.to);
}

std::unique_ptr<geo::Curve> buildPath(const Program& p, const BuildOptions& o) {
  const auto& mv = p.moves;
  std::size_t first = mv.size(), last = 0;
  for (std::size_t i = 0; i < mv.size(); ++i)
    if (mv[i].kind != MoveKind::Rapid) {
      if (first == mv.size()) first = i;
      last = i;
    }
  std::size_t begin = 0, end = mv.size();
  if (o.rapids == BuildOptions::Rapids::Skip) {
    if (first == mv.size()) throw InputError(SourceLoc{o.fileForErrors, 1, 1}, "the program has no feed moves to follow");
    begin = first;
    end = last + 1;
    if (o.chain != BuildOptions::Chain::All) {
      // Feed chains are maximal runs of feed moves; pick the first or the longest.
      std::size_t bestB = first, bestE = first;
      double bestLen = -1.0;
      for (std::size_t i = first; i <= last;) {
        if (mv[i].kind == MoveKind::Rapid) {
          ++i;
          continue;
        }
        std::size_t j = i;
        double len = 0.0;
        while (j <= last && mv[j].kind != MoveKind::Rapid) len += moveLength(p, mv[j++]);
        if (len > bestLen + 1e-12) {
          bestLen = len;
          bestB = i;
          bestE = j;
        }
        if (o.chain == BuildOptions::Chain::First) break;
        i = j;
      }
      begin = bestB;
      end = bestE;
    }
  } else if (mv.empty()) {
    throw InputError(SourceLoc{o.fileForErrors, 1, 1}, "the program has no moves");
  }
  std::vector<std::unique_ptr<geo::Curve>> pieces;
  std::vector<geo::SegmentInfo> info;
  pieces.reserve(end - begin);
  info.reserve(end - begin);
  for (std::size_t i = begin; i < end; ++i) {
    const Move& m = mv[i];
    try {
      pieces.push_back(makeMoveCurve(p, m));
    } catch (const geo::GeometryError& e) {
      throw InputError(SourceLoc{p.files.empty() ? o.fileForErrors : p.files[m.file], std::max(m.line, 1), 1}, e.what());
    }
    geo::SegmentInfo si;
    si.kind = m.kind == MoveKind::Rapid ? geo::SegmentInfo::Kind::Rapid : geo::SegmentInfo::Kind::Feed;
    si.feed_mm_s = m.kind == MoveKind::Rapid ? o.rapidMmS : (o.programFeed ? m.feed : 0.0);
    si.sourceLine = m.line;
    info.push_back(si);
  }
  try {
    return geo::makeComposite(std::move(pieces), std::move(info), o.gapTol);
  } catch (const geo::GeometryError& e) {
    // index() names the later piece of a bad joint.
    std::size_t k = begin + static_cast<std::size_t>(std::max(0, e.index()));
    const Move& m = mv[std::min(k, end - 1)];
    throw InputError(SourceLoc{p.files.empty() ? o.fileForErrors : p.files[m.file], std::max(m.line, 1), 1}, e.what());
  }
}

}  // namespace cl::gcode
