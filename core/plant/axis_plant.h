// One machine axis: the drive and the mechanics it moves.
//
// The simulation calls step() once per sampling period T with the controller
// output u held constant over the period (zero-order hold) and the external
// disturbance d (e.g. cutting force, in the plant's input units) also held.
// Linear dynamics are advanced by their exact ZOH discretisation; nonlinear parts
// (friction, backlash) are integrated with fixed internal sub-steps whose size does
// not depend on T, so results do not depend on the sampling time.
#pragma once

#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "util/param.h"

namespace cl {

class AxisPlant {
 public:
  virtual ~AxisPlant() = default;
  virtual std::string_view type() const = 0;

  // Puts the axis at rest at x0 (mm).
  virtual void reset(double x0) = 0;
  // Advances one sampling period.
  virtual void step(double u, double d) = 0;

  virtual double position() const = 0;  // table position, mm
  virtual double velocity() const = 0;  // mm/s
  // What the position controller may command (|u| <= limit); infinity = no saturation.
  virtual double inputLimit() const { return std::numeric_limits<double>::infinity(); }
  // The input that holds the axis at constant velocity v in steady state, ignoring
  // friction (for feed-forward and analytic checks): type-1 gives v / K.
  virtual double steadyInputForVelocity(double v) const = 0;
  // Added by the plant helper: the input that, on top of steadyInputForVelocity(v),
  // gives the axis the acceleration a (rigid-body / velocity-loop part, ignoring
  // friction and the current lag): type-1 gives tau * a / K. The simulation uses it
  // as AxisControllerContext::ffAccGain = inputForAcceleration(1).
  virtual double inputForAcceleration(double a) const { (void)a; return 0.0; }
};

// Everything a plant factory may need besides its own parameters.
struct PlantContext {
  double T = 1e-3;  // sampling period, s
};

using PlantFactory = std::unique_ptr<AxisPlant> (*)(const ParamValues&, const PlantContext&);

struct PlantEntry {
  const ModelDesc* desc;
  PlantFactory make;
};

// The one table of plant types ("type1", "mass_friction", "second_order", ...).
const std::vector<PlantEntry>& plantTable();
std::vector<const ModelDesc*> plantDescs();
// Throws InputError (no place) for an unknown type.
std::unique_ptr<AxisPlant> makePlant(const ModelConfig& cfg, const PlantContext& ctx);

}  // namespace cl
