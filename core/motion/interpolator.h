// The interpolator: knot points of the reference path, one every sampling period
// T (seed 001 section IV: the CNC interpolator's knot points), along the curve at
// the programmed feed with the chosen speed profile.
//
// Arc-length mode places knot k at arc length s(kT) exactly (the feed is exact
// along the curve). The parametric modes step the curve parameter with the first
// or second order Taylor formula of real-time curve interpolators (Shpitalni,
// Koren & Lo, cited by seed 002):
//   u_{k+1} = u_k + ds/|C'|  -  ds^2 (C'.C'') / (2 |C'|^4)     (second order)
// whose feed fluctuates slightly; both bound the chord error by limiting the
// feed where needed (chord error of a step ds at curvature k is k ds^2 / 8).
#pragma once

#include <cmath>
#include <vector>

#include "geometry/curve.h"
#include "motion/feed_profile.h"

namespace cl::motion {

using geo::Vec3;

enum class StepMode { ArcLength, Taylor1, Taylor2 };

struct InterpolatorSettings {
  double feed = 10.0;            // programmed feed, mm/s (pieces with their own feed override it)
  double rapidFeed = 0.0;        // feed for rapid pieces; 0 = use `feed`
  ProfileLimits limits;
  StepMode mode = StepMode::ArcLength;
  double chordTolerance = 0.0;   // mm; 0 = no chord-error feed limit
  double cornerStopDeg = 1.0;    // trapezoid/S-curve stop at tangent jumps larger than this
};

struct ReferencePath {
  double T = 1e-3;
  std::vector<double> t, s, u;  // time, arc length, curve parameter of each knot
  std::vector<Vec3> p;          // knot points
  std::vector<Vec3> vel, acc;   // reference velocity and acceleration (from the curve and profile)
  double length = 0;            // curve length
  double maxChordError = 0;     // largest chord error of the knot polygon, mm
  std::size_t size() const { return p.size(); }
};

// One knot point of the reference with what the loop needs at it.
struct Knot {
  double t = 0, s = 0, u = 0;  // time, arc length, curve parameter
  Vec3 p = Vec3::Zero();        // point
  Vec3 vel = Vec3::Zero(), acc = Vec3::Zero();
  double kappa = 0;             // curvature of the path at the knot
};

// The knots of one pass, produced one at a time with no storage proportional to
// the run: the simulation reads them as it goes (a 10^7-sample run needs no
// 10^7-entry arrays), interpolate() collects them. Planning (pieces and speed
// profile) happens in the constructor, so duration() and estimatedSize() are
// known before anything per sample is allocated. The curve must outlive the stream.
class KnotStream {
 public:
  // Throws std::invalid_argument for non-positive T or feed.
  KnotStream(const geo::Curve& curve, const InterpolatorSettings& settings, double T);
  double duration() const { return profile_.duration(); }  // s
  double length() const { return length_; }                // mm
  double T() const { return T_; }
  // An upper bound of the number of knots, as a double (it may not fit a size_t).
  double estimatedSize() const { return std::ceil(duration() / T_) + 2.0; }
  // Back to the first knot (the same knots again, bit for bit).
  void restart();
  // The next knot; false after the last one (the end point of the path).
  bool next(Knot& k);
  // Largest chord error of the knot polygon so far (k ds^2 / 8 with the larger
  // curvature of the step's two ends), mm.
  double maxChordError() const { return maxChord_; }

 private:
  const geo::Curve* c_;
  InterpolatorSettings st_;
  double T_;
  SpeedProfile profile_;
  double length_ = 0;
  std::size_t k_ = 0;
  double u_ = 0;           // parametric modes: the curve parameter of the next knot
  bool done_ = false;
  bool havePrev_ = false;
  double prevS_ = 0, prevKappa_ = 0, maxChord_ = 0;
};

// All knots of a pass at once. Throws std::invalid_argument for non-positive T or feed.
ReferencePath interpolate(const geo::Curve& curve, const InterpolatorSettings& settings, double T);

}  // namespace cl::motion
