// Cost of one sampling period of each plant and of the PID update (live tuning runs
// thousands of periods per change, so these are per-sample budgets).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "control/pid.h"
#include "plant/imperfections.h"
#include "plant/mass_friction_plant.h"
#include "plant/second_order_plant.h"
#include "plant/type1_plant.h"

namespace {

// Closed loop around one plant: a P controller tracks r(t) = A sin(w t), so the
// axis accelerates, cruises, reverses and (with friction) sticks, as on a circle.
// The reference is tabulated once (10 s at 1 ms) so the timed loop holds the plant
// step and one multiply only. Reported per plant step.
const std::vector<double>& reference(double amp, double w) {
  static const std::vector<double> r = [&] {
    std::vector<double> v(10000);
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = amp * std::sin(w * 1e-3 * static_cast<double>(k));
    return v;
  }();
  return r;
}

void closedLoop(benchmark::State& state, cl::AxisPlant& plant, double kp, double amp, double w) {
  const std::vector<double>& r = reference(amp, w);
  plant.reset(0.0);
  std::size_t k = 0;
  for (auto _ : state) {
    plant.step(kp * (r[k] - plant.position()), 0.0);
    if (++k == r.size()) k = 0;
    benchmark::DoNotOptimize(plant.position());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Type1_Linear(benchmark::State& state) {
  cl::Type1Plant p(cl::Type1Plant::defaults(), 1e-3);
  closedLoop(state, p, 5.0, 10.0, 6.2);
}
BENCHMARK(BM_Type1_Linear);

// The same step without feedback: the input does not wait for the last position, so
// this is the step's own cost rather than the loop's latency.
void BM_Type1_Linear_OpenLoop(benchmark::State& state) {
  cl::Type1Plant p(cl::Type1Plant::defaults(), 1e-3);
  const std::vector<double>& r = reference(10.0, 6.2);
  p.reset(0.0);
  std::size_t k = 0;
  for (auto _ : state) {
    p.step(r[k], 0.0);
    if (++k == r.size()) k = 0;
  }
  benchmark::DoNotOptimize(p.position());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Type1_Linear_OpenLoop);

void BM_Type1_Friction(benchmark::State& state) {
  auto prm = cl::Type1Plant::defaults();
  prm.coulomb = 0.2;
  prm.stat = 0.05;
  cl::Type1Plant p(prm, 1e-3);
  closedLoop(state, p, 5.0, 10.0, 6.2);
}
BENCHMARK(BM_Type1_Friction);

void BM_Type1_FrictionCurrentLag(benchmark::State& state) {
  auto prm = cl::Type1Plant::defaults();
  prm.coulomb = 0.2;
  prm.stat = 0.05;
  prm.currentLag = 0.002;
  cl::Type1Plant p(prm, 1e-3);
  closedLoop(state, p, 5.0, 10.0, 6.2);
}
BENCHMARK(BM_Type1_FrictionCurrentLag);

// Seed 000 Table 1 X axis on a 10 mm circle at 62 mm/s: about a third of the time
// below the 20 mm/s where the Stribeck term matters and RK4 sub-steps run.
void BM_MassFriction_Circle(benchmark::State& state) {
  cl::MassFrictionPlant p(cl::MassFrictionPlant::defaults(), 1e-3);
  closedLoop(state, p, 5.0, 10.0, 6.2);
}
BENCHMARK(BM_MassFriction_Circle);

// Worst case: creeping at low speed, every period sub-stepped.
void BM_MassFriction_LowSpeed(benchmark::State& state) {
  cl::MassFrictionPlant p(cl::MassFrictionPlant::defaults(), 1e-3);
  p.reset(0.0);
  for (auto _ : state) {
    p.step(4.2, 0.0);
    if (p.velocity() > 15.0) p.reset(0.0);
    benchmark::DoNotOptimize(p.position());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MassFriction_LowSpeed);

void BM_SecondOrder(benchmark::State& state) {
  cl::SecondOrderPlant p(cl::SecondOrderPlant::defaults(), 1e-3);
  closedLoop(state, p, 5.0, 10.0, 6.2);
}
BENCHMARK(BM_SecondOrder);

void BM_Imperfect_Type1_BacklashEncoderNoise(benchmark::State& state) {
  cl::ParamValues v = cl::defaultValues(cl::imperfectionsDesc());
  v.set("backlash_mm", 0.005);
  v.set("resolution_mm", 0.0005);
  v.set("noise_mm", 0.0002);
  cl::ImperfectPlant p(std::make_unique<cl::Type1Plant>(cl::Type1Plant::defaults(), 1e-3), v, 1e-3);
  closedLoop(state, p, 5.0, 10.0, 6.2);
}
BENCHMARK(BM_Imperfect_Type1_BacklashEncoderNoise);

void BM_PidUpdate(benchmark::State& state) {
  cl::PidController::Gains g;
  g.kp = 5;
  g.ki = 20;
  g.kd = 0.01;
  g.filter = 0.001;
  g.velocityFf = 1;
  cl::PidController c(cl::pidControllerDesc(), g, cl::AxisControllerContext{1e-3, 0.1, 0.0045});
  c.setOutputLimit(100.0);
  double e = 0.0;
  for (auto _ : state) {
    e = 0.999 * e + 1e-4;
    benchmark::DoNotOptimize(c.update({e, 62.0, 0.0}));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PidUpdate);

}  // namespace
