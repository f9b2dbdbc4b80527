#include "motion/interpolator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace cl::motion {

namespace {

struct Breaks {
  std::vector<double> u;       // piece boundaries in u, including both ends
  std::vector<double> s;       // their arc lengths
  std::vector<double> vmax;    // per piece
  std::vector<bool> stop;      // per piece: exact stop at its start
};

double tangentTurnDeg(const geo::Curve& c, double u) {
  const double h = 1e-9 * std::max(1.0, std::fabs(c.u1() - c.u0()));
  Vec3 a = c.tangent(std::max(c.u0(), u - h)), b = c.tangent(std::min(c.u1(), u + h));
  double d = std::clamp(a.dot(b), -1.0, 1.0);
  return std::acos(d) * 180.0 / std::numbers::pi;
}

double maxCurvature(const geo::Curve& c, double ua, double ub) {
  // Straight pieces (lines, polyline segments) are the bulk of long programs; they
  // need no dense sampling. A piece is straight when its arc length equals its chord
  // (any bend makes the arc longer), which unlike zero curvature at a few sample
  // points cannot mistake an S-shaped spline with straight ends for a line.
  const double arc = c.lengthAt(ub) - c.lengthAt(ua);
  if (arc - (c.point(ub) - c.point(ua)).norm() <= 1e-12 * arc) return 0;
  double k = 0;
  const int n = 64;  // samples per piece; the cap below keeps a 5 % margin for what they miss
  for (int i = 0; i <= n; ++i) k = std::max(k, c.curvature(ua + (ub - ua) * i / n));
  return k;
}

Breaks planPieces(const geo::Curve& c, const InterpolatorSettings& st, double T) {
  Breaks b;
  b.u.push_back(c.u0());
  const auto* seg = c.segments();
  std::vector<double> cuts = c.corners();
  if (seg)
    for (std::size_t i = 1; i < seg->size(); ++i) cuts.push_back(static_cast<double>(i));
  std::sort(cuts.begin(), cuts.end());
  for (double u : cuts)
    if (u > b.u.back() && u < c.u1()) b.u.push_back(u);
  b.u.push_back(c.u1());
  const std::size_t n = b.u.size() - 1;
  b.s.resize(n + 1);
  for (std::size_t i = 0; i <= n; ++i) b.s[i] = i == n ? c.length() : c.lengthAt(b.u[i]);
  b.vmax.resize(n);
  b.stop.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    double v = st.feed;
    if (seg) {
      std::size_t idx = std::min(seg->size() - 1, static_cast<std::size_t>(std::floor(0.5 * (b.u[i] + b.u[i + 1]))));
      const auto& info = (*seg)[idx];
      if (info.kind == geo::SegmentInfo::Kind::Rapid && st.rapidFeed > 0) v = st.rapidFeed;
      else if (info.feed_mm_s > 0) v = info.feed_mm_s;
    }
    if (st.chordTolerance > 0) {
      double k = maxCurvature(c, b.u[i], b.u[i + 1]);
      if (k > 0) v = std::min(v, 0.95 * std::sqrt(8.0 * st.chordTolerance / k) / T);
    }
    b.vmax[i] = v;
    if (i > 0 && st.limits.profile != Profile::Constant && tangentTurnDeg(c, b.u[i]) > st.cornerStopDeg)
      b.stop[i] = true;
  }
  return b;
}

// Point, velocity and acceleration of the reference at parameter u moving at speed v
// with tangential acceleration a; returns the curvature there.
double fillDerivatives(const geo::Curve& c, double u, double v, double a, Vec3& p, Vec3& vel, Vec3& acc) {
  Vec3 d1, d2;
  c.eval(u, p, d1, d2);
  double n1 = d1.norm();
  if (n1 == 0) {
    vel.setZero();
    acc.setZero();
    return 0.0;
  }
  Vec3 tan = d1 / n1;
  // Curvature vector (d2 minus its tangential part) / |d1|^2.
  Vec3 kvec = (d2 - d2.dot(tan) * tan) / (n1 * n1);
  vel = v * tan;
  acc = a * tan + v * v * kvec;
  return kvec.norm();
}

}  // namespace

ReferencePath interpolate(const geo::Curve& c, const InterpolatorSettings& st, double T) {
  if (!(T > 0) || !std::isfinite(T)) throw std::invalid_argument("sampling time must be > 0");
  if (!(st.feed > 0) || !std::isfinite(st.feed)) throw std::invalid_argument("feed must be > 0");
  Breaks b = planPieces(c, st, T);
  std::vector<FeedPiece> pieces(b.vmax.size());
  for (std::size_t i = 0; i < pieces.size(); ++i)
    pieces[i] = FeedPiece{b.s[i + 1] - b.s[i], b.vmax[i], b.stop[i]};
  SpeedProfile prof(pieces, st.limits);

  ReferencePath r;
  r.T = T;
  r.length = c.length();
  const double total = prof.duration();
  const std::size_t est = static_cast<std::size_t>(std::ceil(total / T)) + 2;
  r.t.reserve(est);
  r.s.reserve(est);
  r.u.reserve(est);
  r.p.reserve(est);
  r.vel.reserve(est);
  r.acc.reserve(est);

  std::vector<double> kappa;  // curvature at each knot, for the chord errors
  kappa.reserve(est);
  auto push = [&](double t, double s, double u, double v, double a) {
    Vec3 p, vel, acc;
    kappa.push_back(fillDerivatives(c, u, v, a, p, vel, acc));
    r.t.push_back(t);
    r.s.push_back(s);
    r.u.push_back(u);
    r.p.push_back(p);
    r.vel.push_back(vel);
    r.acc.push_back(acc);
  };

  if (st.mode == StepMode::ArcLength) {
    // Knot k at s(kT); the last knot is the end point exactly (its step is shorter).
    for (std::size_t k = 0;; ++k) {
      double t = static_cast<double>(k) * T;
      double s, v, a;
      prof.at(t, s, v, a);
      bool last = t >= total || s >= r.length;
      if (last) {
        push(t, r.length, c.u1(), st.limits.profile == Profile::Constant ? v : 0.0, 0.0);
        break;
      }
      push(t, s, c.paramAt(s), v, a);
    }
  } else {
    // Parametric (Taylor) stepping at the planned speed.
    double u = c.u0();
    for (std::size_t k = 0;; ++k) {
      double t = static_cast<double>(k) * T;
      double s, v, a;
      prof.at(t, s, v, a);
      bool last = t >= total || u >= c.u1();
      if (last) {
        push(t, r.length, c.u1(), st.limits.profile == Profile::Constant ? v : 0.0, 0.0);
        break;
      }
      push(t, c.lengthAt(u), u, v, a);
      Vec3 p, d1, d2;
      c.eval(u, p, d1, d2);
      double n1 = d1.norm();
      double ds = v * T + 0.5 * a * T * T;
      if (n1 == 0) break;
      double du = ds / n1;
      if (st.mode == StepMode::Taylor2) du -= ds * ds * d1.dot(d2) / (2.0 * std::pow(n1, 4));
      u = std::min(c.u1(), u + std::max(du, 0.0));
    }
  }

  // Chord error of each step, k ds^2 / 8 with the larger curvature of its two ends
  // (exact for arcs to O(ds^4); no extra curve evaluations).
  for (std::size_t k = 1; k < r.size(); ++k) {
    double ds = r.s[k] - r.s[k - 1];
    double k2 = std::max(kappa[k], kappa[k - 1]);
    r.maxChordError = std::max(r.maxChordError, k2 * ds * ds / 8.0);
  }
  return r;
}

}  // namespace cl::motion
