// The one table of per-axis controller types, used by the scenario reader, the CLI
// and the GUI.
#include <cmath>

#include "control/axis_controller.h"
#include "control/pid.h"

namespace cl {

const std::vector<AxisControllerEntry>& axisControllerTable() {
  static const std::vector<AxisControllerEntry> table = {
      {&pControllerDesc(), &makePController},
      {&pdControllerDesc(), &makePdController},
      {&pidControllerDesc(), &makePidController},
  };
  return table;
}

std::vector<const ModelDesc*> axisControllerDescs() {
  std::vector<const ModelDesc*> out;
  for (const auto& e : axisControllerTable()) out.push_back(e.desc);
  return out;
}

std::unique_ptr<AxisController> makeAxisController(const ModelConfig& cfg,
                                                   const AxisControllerContext& ctx) {
  if (!(std::isfinite(ctx.T) && ctx.T > 0))
    throw InputError({}, "axis controller: the sampling time must be a positive number of seconds");
  for (const auto& e : axisControllerTable()) {
    if (e.desc->type != cfg.type) continue;
    checkParams(cfg.values, *e.desc, "controller");
    return e.make(cfg.values, ctx);
  }
  throw InputError({}, "unknown axis controller type '" + cfg.type + "': expected " +
                           listTypes(axisControllerDescs()));
}

}  // namespace cl
