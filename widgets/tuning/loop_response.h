// Step and ramp responses of one axis's closed loop, from the exact discrete loop
// of core/frequency/loop.h simulated sample by sample (no friction, saturation or
// backlash: the linear model the margins are read from):
//   y_k = c x_k,  e_k = r_k - y_k,
//   u_k = kp e_k + ki I_k + D_k + u_ff,k,   I_k = I_{k-1} + T e_k,
//   D_k = a D_{k-1} + kd / (T_f + T) (e_k - e_{k-1}),  a = T_f / (T_f + T),
//   x_{k+1} = phi x_k + gamma u_k,
// which is C(z) = kp + ki T z / (z - 1) + kd / (T_f + T) (z - 1) / (z - a) of loop.h.
// The step is fed back only (its response is the closed loop T); the ramp r_k = v k T
// also gets the velocity feed-forward u_ff = ffVel v, as the simulator gives it, so
// its following error settles at f (1 - velocity_ff) / K_v (loop.h's AxisAnalysis).
#pragma once

#include <vector>

#include "frequency/loop.h"

namespace cl::gui::tuning {

struct TimeResponse {
  std::vector<double> t;  // s
  std::vector<double> r;  // reference, mm
  std::vector<double> y;  // position, mm
  std::vector<double> e;  // r - y, mm
};

// Samples to show: three crossover periods (a well-damped loop has settled), at
// least 200 and at most 20000; 2000 when there is no crossover.
int responseSamples(const freq::LoopModel& m, double crossoverHz);

// Response to a unit step of the reference (1 mm at k = 0).
TimeResponse stepResponse(const freq::LoopModel& m, int samples);
// Response to a ramp of `rate` mm/s starting at k = 0.
TimeResponse rampResponse(const freq::LoopModel& m, double rate, int samples);

}  // namespace cl::gui::tuning
