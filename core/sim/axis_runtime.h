// One axis during a run: its plant (with backlash and sensor imperfections when the
// scenario asks for them) and its position controller, with the plant's saturation
// applied to the command.
#pragma once

#include <algorithm>
#include <memory>

#include "control/axis_controller.h"
#include "plant/axis_plant.h"
#include "plant/imperfections.h"
#include "sim/scenario.h"

namespace cl::sim {

class AxisRuntime {
 public:
  AxisRuntime(const AxisSpec& spec, double T);
  void reset(double x0);
  double position() const { return plant_->position(); }
  // What the controller sees: the encoder reading, or the true position on an ideal axis.
  double measured() const { return imperfect_ ? imperfect_->measuredPosition() : plant_->position(); }
  double control(const AxisControlInput& in) { return ctrl_->update(in); }
  // Applies the saturation, advances the plant one period; returns the applied input.
  double step(double u, double d) {
    double applied = std::clamp(u, -limit_, limit_);
    plant_->step(applied, d);
    return applied;
  }

 private:
  std::unique_ptr<AxisPlant> plant_;
  ImperfectPlant* imperfect_ = nullptr;  // plant_ itself when wrapped
  std::unique_ptr<AxisController> ctrl_;
  double limit_;
};

}  // namespace cl::sim
