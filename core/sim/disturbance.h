// External load on the axes (seed 001 eqs 3-5): a cutting force D_c = D_0 + K_c f^gamma
// at a fixed angle to the path tangent, plus the time-varying end-milling force of
// seed 003 when the scenario names one (disturbance.cutting).
#pragma once

#include <memory>

#include "estimate/sample.h"
#include "sim/scenario.h"

namespace cl {
class CuttingDisturbance;
}

namespace cl::sim {

class Disturbance {
 public:
  Disturbance(const Scenario& s, double T);
  ~Disturbance();
  Disturbance(Disturbance&&) noexcept;
  void reset() {}
  // Load in plant-input units per axis at this sample (subtracted from the
  // controller output by the plants: positive along +x resists motion towards +x).
  Vec3 force(const SampleState& st);

 private:
  double d0_ = 0, kc_ = 0, gamma_ = 0.73, start_ = 0, gain_ = 1;
  double cosPhi_ = 1, sinPhi_ = 0;
  bool active_ = false;
  std::unique_ptr<CuttingDisturbance> cutting_;  // seed 003 end-mill model, or null
};

}  // namespace cl::sim
