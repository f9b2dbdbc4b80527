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

namespace {

SpeedProfile planProfile(const geo::Curve& c, const InterpolatorSettings& st, double T) {
  if (!(T > 0) || !std::isfinite(T)) throw std::invalid_argument("sampling time must be > 0");
  if (!(st.feed > 0) || !std::isfinite(st.feed)) throw std::invalid_argument("feed must be > 0");
  Breaks b = planPieces(c, st, T);
  std::vector<FeedPiece> pieces(b.vmax.size());
  for (std::size_t i = 0; i < pieces.size(); ++i)
    pieces[i] = FeedPiece{b.s[i + 1] - b.s[i], b.vmax[i], b.stop[i]};
  return SpeedProfile(pieces, st.limits);
}

}  // namespace

KnotStream::KnotStream(const geo::Curve& c, const InterpolatorSettings& st, double T)
    : c_(&c), st_(st), T_(T), profile_(planProfile(c, st, T)), length_(c.length()) {
  restart();
}

void KnotStream::restart() {
  k_ = 0;
  u_ = c_->u0();
  done_ = false;
  havePrev_ = false;
  prevS_ = prevKappa_ = maxChord_ = 0;
}

bool KnotStream::next(Knot& kn) {
  if (done_) return false;
  const geo::Curve& c = *c_;
  const double t = static_cast<double>(k_) * T_;
  ++k_;
  double s, v, a;
  profile_.at(t, s, v, a);
  auto fill = [&](double ks, double ku, double kv, double ka) {
    kn.t = t;
    kn.s = ks;
    kn.u = ku;
    kn.kappa = fillDerivatives(c, ku, kv, ka, kn.p, kn.vel, kn.acc);
  };
  const double endV = st_.limits.profile == Profile::Constant ? v : 0.0;
  if (st_.mode == StepMode::ArcLength) {
    // Knot k at s(kT); the last knot is the end point exactly (its step is shorter).
    if (t >= profile_.duration() || s >= length_) {
      fill(length_, c.u1(), endV, 0.0);
      done_ = true;
    } else {
      fill(s, c.paramAt(s), v, a);
    }
  } else {
    // Parametric (Taylor) stepping at the planned speed.
    if (t >= profile_.duration() || u_ >= c.u1()) {
      fill(length_, c.u1(), endV, 0.0);
      done_ = true;
    } else {
      const double u = u_;
      fill(c.lengthAt(u), u, v, a);
      Vec3 p, d1, d2;
      c.eval(u, p, d1, d2);
      double n1 = d1.norm();
      double ds = v * T_ + 0.5 * a * T_ * T_;
      if (n1 == 0) {
        done_ = true;  // a stationary point: the path cannot be followed further
      } else {
        double du = ds / n1;
        if (st_.mode == StepMode::Taylor2) du -= ds * ds * d1.dot(d2) / (2.0 * std::pow(n1, 4));
        u_ = std::min(c.u1(), u + std::max(du, 0.0));
      }
    }
  }
  // Chord error of the step to this knot, k ds^2 / 8 with the larger curvature of
  // its two ends (exact for arcs to O(ds^4); no extra curve evaluations).
  if (havePrev_) {
    const double ds = kn.s - prevS_;
    const double k2 = std::max(kn.kappa, prevKappa_);
    maxChord_ = std::max(maxChord_, k2 * ds * ds / 8.0);
  }
  havePrev_ = true;
  prevS_ = kn.s;
  prevKappa_ = kn.kappa;
  return true;
}

ReferencePath interpolate(const geo::Curve& c, const InterpolatorSettings& st, double T) {
  KnotStream stream(c, st, T);
  ReferencePath r;
  r.T = T;
  r.length = stream.length();
  const std::size_t est = static_cast<std::size_t>(std::min(stream.estimatedSize(), 1e9));
  r.t.reserve(est);
  r.s.reserve(est);
  r.u.reserve(est);
  r.p.reserve(est);
  r.vel.reserve(est);
  r.acc.reserve(est);
  Knot kn;
  while (stream.next(kn)) {
    r.t.push_back(kn.t);
    r.s.push_back(kn.s);
    r.u.push_back(kn.u);
    r.p.push_back(kn.p);
    r.vel.push_back(kn.vel);
    r.acc.push_back(kn.acc);
  }
  r.maxChordError = stream.maxChordError();
  return r;
}

}  // namespace cl::motion
