// Per-axis position controller (P / PD / PID with anti-windup, derivative filter
// and velocity / acceleration feed-forward).
#pragma once

#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "util/param.h"

namespace cl {

struct AxisControlInput {
  double error = 0.0;   // reference - measured position, mm (plus any contour correction)
  double refVel = 0.0;  // reference velocity, mm/s (for feed-forward)
  double refAcc = 0.0;  // reference acceleration, mm/s^2
};

class AxisController {
 public:
  virtual ~AxisController() = default;
  virtual std::string_view type() const = 0;
  virtual void reset() = 0;
  // One sample; returns the controller output u (before the plant's saturation).
  virtual double update(const AxisControlInput& in) = 0;
  // The plant's input limit, for anti-windup (infinity = none).
  virtual void setOutputLimit(double limit) = 0;
};

struct AxisControllerContext {
  double T = 1e-3;
  // For feed-forward: input per unit velocity and per unit acceleration of this
  // axis's plant (from AxisPlant::steadyInputForVelocity).
  double ffVelGain = 0.0;
  double ffAccGain = 0.0;
};

using AxisControllerFactory = std::unique_ptr<AxisController> (*)(const ParamValues&,
                                                                  const AxisControllerContext&);
struct AxisControllerEntry {
  const ModelDesc* desc;
  AxisControllerFactory make;
};
const std::vector<AxisControllerEntry>& axisControllerTable();
std::vector<const ModelDesc*> axisControllerDescs();
std::unique_ptr<AxisController> makeAxisController(const ModelConfig& cfg,
                                                   const AxisControllerContext& ctx);

}  // namespace cl
