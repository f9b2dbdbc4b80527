// Until the frequency area's axisMargins() is merged, K_v comes from the closed
// form of a type-1 drive under P / PD control: K_v = kp K (seed 001 eq 2), and the
// margins are not available.
#include "tune/loop_figures.h"

namespace cl::tune {

bool marginsAvailable() { return false; }

std::vector<AxisFigures> axisFigures(const Scenario& s) {
  std::vector<AxisFigures> out;
  for (const AxisSpec& a : s.axes) {
    AxisFigures f;
    f.axis = a.name;
    const bool type1 = a.plant.type == "type1";
    const double ki = a.controller.values.get("ki", 0.0);
    if (type1 && ki == 0.0) {
      f.hasKv = true;
      f.kvPerS = a.controller.values.get("kp", 0.0) * a.plant.values.get("gain_per_s");  // seed 001 eq 2
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace cl::tune
