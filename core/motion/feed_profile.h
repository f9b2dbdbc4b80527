// One-dimensional motion along arc length: the speed profile the interpolator
// follows. A path is split into pieces with their own feed limit (G-code F words
// give one per move); the profile starts and ends at rest (except "constant",
// which jumps to the programmed feed like the papers' simulations) and respects
// the acceleration (trapezoid) or acceleration and jerk (S-curve) limits.
#pragma once

#include <vector>

namespace cl::motion {

enum class Profile { Constant, Trapezoid, SCurve };

struct ProfileLimits {
  Profile profile = Profile::Constant;
  double accel = 500.0;   // mm/s^2 (trapezoid, S-curve)
  double jerk = 1e4;      // mm/s^3 (S-curve)
};

// A change of speed from v0 to v1 under the limits; time, length and state at a time.
struct Transition {
  double v0 = 0, v1 = 0;
  double sign = 0;        // +1 accelerating, -1 braking, 0 none
  double tj = 0, ta = 0;  // jerk-phase and constant-acceleration-phase durations
  double apeak = 0;       // peak |acceleration|
  double jerk = 0;        // |jerk| (infinite jerk: tj = 0)
  double duration() const { return 2 * tj + ta; }
  double length() const { return 0.5 * (v0 + v1) * duration(); }  // symmetric phases
  // Distance, speed and acceleration at time tau in [0, duration()].
  void at(double tau, double& s, double& v, double& a) const;
};
Transition makeTransition(double v0, double v1, const ProfileLimits& lim);

// A piece of the path with its own speed limit; `stopAtStart` forces zero speed
// at its start (sharp corner, exact stop).
struct FeedPiece {
  double length = 0;   // mm
  double vmax = 0;     // mm/s
  bool stopAtStart = false;
};

// The planned profile: a sequence of phases (transition or cruise) covering the
// whole path; evaluate s(t), v(t), a(t) for increasing t.
class SpeedProfile {
 public:
  SpeedProfile(const std::vector<FeedPiece>& pieces, const ProfileLimits& lim);
  double duration() const { return totalTime_; }
  double length() const { return totalLength_; }
  // State at time t (clamped to [0, duration]). Calls with increasing t are O(1)
  // amortised (the current phase is remembered).
  void at(double t, double& s, double& v, double& a) const;

 private:
  struct Phase {
    double t0, s0;     // start time and distance
    double duration;
    bool cruise;
    double v;          // cruise speed
    Transition tr;     // when !cruise
  };
  std::vector<Phase> phases_;
  double totalTime_ = 0, totalLength_ = 0;
  mutable std::size_t cursor_ = 0;
  void addPiece(double length, double v0, double v1, double vmax, const ProfileLimits& lim);
};

}  // namespace cl::motion
