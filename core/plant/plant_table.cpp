// The one table of plant types, used by the scenario reader, the CLI and the GUI.
#include <cmath>

#include "plant/axis_plant.h"
#include "plant/mass_friction_plant.h"
#include "plant/second_order_plant.h"
#include "plant/type1_plant.h"

namespace cl {

const std::vector<PlantEntry>& plantTable() {
  static const std::vector<PlantEntry> table = {
      {&type1Desc(), &makeType1Plant},
      {&massFrictionDesc(), &makeMassFrictionPlant},
      {&secondOrderDesc(), &makeSecondOrderPlant},
  };
  return table;
}

std::vector<const ModelDesc*> plantDescs() {
  std::vector<const ModelDesc*> out;
  for (const auto& e : plantTable()) out.push_back(e.desc);
  return out;
}

std::unique_ptr<AxisPlant> makePlant(const ModelConfig& cfg, const PlantContext& ctx) {
  if (!(std::isfinite(ctx.T) && ctx.T > 0))
    throw InputError({}, "plant: the sampling time must be a positive number of seconds");
  for (const auto& e : plantTable()) {
    if (e.desc->type != cfg.type) continue;
    // Values set in code (GUI, studies) get the same range checks as a file.
    checkParams(cfg.values, *e.desc, "plant");
    return e.make(cfg.values, ctx);
  }
  throw InputError({}, "unknown plant type '" + cfg.type + "': expected " + listTypes(plantDescs()));
}

}  // namespace cl
