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

// Throws std::invalid_argument for non-positive T or feed.
ReferencePath interpolate(const geo::Curve& curve, const InterpolatorSettings& settings, double T);

}  // namespace cl::motion
