// Plants under their papers' controllers: seed 000 Table 1 (mass with friction, PID).
#include <gtest/gtest.h>

#include <cmath>

#include "control/pid.h"
#include "plant/mass_friction_plant.h"

using namespace cl;

namespace {

struct Seed000Axis { double m, fc, fs; };

}  // namespace

TEST(ClosedLoop, Seed000TableOnePidTracksA45mmPerSecondRamp) {
  // Seed 000 Table 1: m 0.45 / 0.65 kg, B 0.01 N*s/mm, f_c 3 / 4 N, f_s 1 / 1.5 N,
  // alpha 2 s/mm, PID 5 / 20 / 0.01, T = 1 ms. A ramp at 45 mm/s (the paper's 2.7 m/min):
  // from rest the axis first sticks until kp e + ki int e exceeds f_c + f_s, then the
  // loop (type 2 through the integrator) must settle and track with |e| < 0.1 mm.
  for (Seed000Axis ax : {Seed000Axis{0.45, 3, 1}, Seed000Axis{0.65, 4, 1.5}}) {
    MassFrictionPlant::Params p = MassFrictionPlant::defaults();
    p.mass = ax.m;
    p.coulomb = ax.fc;
    p.stat = ax.fs;
    MassFrictionPlant plant(p, 1e-3);
    PidController::Gains g;
    g.kp = 5;
    g.ki = 20;
    g.kd = 0.01;
    PidController pid(pidControllerDesc(), g, AxisControllerContext{1e-3, 0, 0});
    plant.reset(0.0);
    pid.reset();
    const double f = 45.0, T = 1e-3;
    double peakAfter = 0, peak = 0, lastSecond = 0;
    for (int k = 0; k < 3000; ++k) {
      const double e = f * k * T - plant.position();
      peak = std::max(peak, std::abs(e));
      if (k * T >= 1.0) peakAfter = std::max(peakAfter, std::abs(e));
      if (k * T >= 2.0) lastSecond = std::max(lastSecond, std::abs(e));
      plant.step(pid.update({e, f, 0}), 0.0);
      ASSERT_LT(std::abs(e), 5.0) << "unstable at k = " << k;
    }
    EXPECT_LT(peakAfter, 0.1) << "m = " << ax.m;  // settled tracking
    EXPECT_LT(lastSecond, 0.01) << "m = " << ax.m;  // the integrator removes the friction error
    EXPECT_GT(peak, 0.3);  // the start-up stick is real: (f_c + f_s) / kp order of error
  }
}
